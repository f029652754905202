/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Derivative work
    This file is derivative work of OpenFOAM: it follows, in OpenFOAM v1912,
        applications/solvers/multiphase/twoPhaseEulerFoam/
        phaseCompressibleTurbulenceModels/phaseCompressibleTurbulenceModels.C
    (Copyright (C) 2014-2016 OpenFOAM Foundation).
-------------------------------------------------------------------------------
    Registers cohesiveKineticTheory in the RAS table of the phase-compressible
    turbulence models of twoPhaseEulerFoam (the table the stock kineticTheory
    is in), so that 'RASModel cohesiveKineticTheory;' selects it.
\*---------------------------------------------------------------------------*/

#include "cohesiveKineticTheoryModel.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    typedef RASModel<EddyDiffusivity<phaseCompressibleTurbulenceModel>>
        RASphaseCompressibleModel;

namespace RASModels
{
    defineTypeNameAndDebug(cohesiveKineticTheoryModel, 0);

    addToRunTimeSelectionTable
    (
        RASphaseCompressibleModel,
        cohesiveKineticTheoryModel,
        dictionary
    );
}
}

// ************************************************************************* //
