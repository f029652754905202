/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

// controlDict writeAtEnd (default yes): make the coming step a write time
// when it is the one that ends the run.
//
// Why: v1912 counts the write grid of runTime/adjustableRunTime from the
// start time, so a restart from a time off the grid (the last write of an
// interrupted run, or the divergence guard's) ends between two write times
// and its last steps, fields and statistics, were lost; the study tool
// resumes from the last write.  The step is flagged before ++runTime
// (Time::writeOnce), so write.H writes it like any write time and the
// function objects write their restart state at the closing execute().
// The test is Time::run()'s own: the new time t + deltaT ends the run when
// it is at least endTime - deltaT/2.
if
(
    writeAtEnd
 && runTime.value() + runTime.deltaTValue()
 >= runTime.endTime().value() - 0.5*runTime.deltaTValue()
)
{
    runTime.writeOnce();
}
