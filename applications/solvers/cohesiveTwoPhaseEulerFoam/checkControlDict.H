/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
-------------------------------------------------------------------------------
License
    This file is part of cohesiveFoam, free software under the GNU General
    Public License v3 or later (GPL-3.0-or-later); see COPYING.
\*---------------------------------------------------------------------------*/

// Before createTime.H: see cohesiveInputChecks.H
checkControlDictBeforeTime(args);
