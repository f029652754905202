/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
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
