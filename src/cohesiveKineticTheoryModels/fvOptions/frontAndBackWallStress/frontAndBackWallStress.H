/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Provenance
    Johnson & Jackson (1987), J. Fluid Mech. 176: the collisional partial
    slip; Jenike (1964), Bull. Utah Eng. Exp. Stn. 123: the wall cohesion
    of a cohesive powder; the law is adhesiveWallLaw.H's, as on the side
    walls (adhesiveJohnsonJacksonSlip).  Li, Grace & Bi (2010), Powder
    Technol. 203: the front and back walls of a pseudo-2D bed change its
    hydrodynamics, so a 2D simulation of one must account for them.
-------------------------------------------------------------------------------
Class
    Foam::fv::frontAndBackWallStress

Description
    The shear stress of the front and back walls of a pseudo-2D bed (depth
    W, both walls particle walls) on the solids of a 2D simulation of it,
    which has no such walls (front and back empty), as a momentum sink of
    the solids phase.

    Across the depth the solids velocity is taken as the plane Poiseuille
    profile with slip at the walls: its wall shear rate is 6 (u - u_w)/W, u
    the depth-averaged (the 2D) velocity.  The wall is the partial-slip
    wall law of the side walls (adhesiveWallLaw.H) with the distance
    coefficient d = 6/W, the no-slip stress of that profile:
        tau_w = alpha rho nu (6/W) f |u|,   f = min(f_JJ + f_a, 1),
    with Johnson and Jackson's slip f_JJ (specularityCoefficient) and the
    wall cohesion f_a (wallAdhesion x the yield stress tau_y).  Both walls
    take 2 tau_w/W per unit volume out of the solids momentum, implicitly:
        S = -K u,   K = (2/W) alpha rho nu (6/W) f = 12 alpha rho nu f/W^2,
    f from the velocity of the current iterate (as the side walls' f).  The
    no-slip limit f = 1 is the Hele-Shaw friction 12 mu/W^2 of the solids'
    effective viscosity; a held bed creeps at the speed its weight can drive
    against it.  With nDepth 3 cells across the depth the resolved wall
    cell of a pseudo-2D mesh has the same d = 2/(W/3) = 6/W.

    Not included: the walls' flux of granular energy (Johnson-Jackson's
    production by slip and dissipation by wall collisions: 0.014/eps_s of
    the bulk collisional dissipation at W = 21.6 d_p, e = 0.9 and e_w =
    0.955, 3 % at eps_s 0.5) and the gas's wall friction (12 mu_g/W^2 =
    21 kg/m^3/s at W = 3.2 mm, below 1e-3 of the packed bed's drag
    coefficient).

    The mesh must be 2D (one empty direction: the walls' normal); a mesh
    that resolves the depth has the walls already, and is refused.  The
    walls' stress on the solids, tau_w [Pa] of each wall at the last
    momentum assembly, is written as the field tauFrontAndBack.<phase>.

    Why: the front and back walls hold a strongly cohesive pseudo-2D bed on
    the distributor where a 2D bed lifts as a plug (docs/model-
    identification.md, "The front and back walls hold the bed"); resolving
    the depth costs nDepth times the cells.

    Usage, in constant/fvOptions (the library libcohesiveKineticTheoryModels
    loaded by controlDict's libs):
    \verbatim
    frontAndBackWalls
    {
        type                    frontAndBackWallStress;
        phase                   particles;
        depth                   0.0032;     // W [m], > 0 (optional: the
                                            // 2D mesh's thickness)
        specularityCoefficient  0.01;       // [0, 1]
        wallAdhesion            0.5;        // c_w/tau_y, >= 0
    }
    \endverbatim

    References:
    \verbatim
        Johnson, P. C., Jackson, R. (1987).  Frictional-collisional
        constitutive relations for granular materials, with application to
        plane shearing.  J. Fluid Mech. 176, 67-93.
        Jenike, A. W. (1964).  Storage and flow of solids.  Bulletin 123,
        Utah Engineering Experiment Station.
        Li, T., Grace, J., Bi, X. (2010).  Study of wall boundary condition
        in numerical simulations of bubbling fluidized beds.  Powder
        Technol. 203, 447-457.
    \endverbatim

SourceFiles
    frontAndBackWallStress.C

\*---------------------------------------------------------------------------*/

#ifndef frontAndBackWallStress_H
#define frontAndBackWallStress_H

#include "fvOption.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{

/*---------------------------------------------------------------------------*\
                   Class frontAndBackWallStress Declaration
\*---------------------------------------------------------------------------*/

class frontAndBackWallStress
:
    public option
{
    // Private Data

        //- The solids phase
        word phaseName_;

        //- Bed depth W, the distance between the walls [m]
        scalar depth_;

        //- Johnson-Jackson specularity coefficient of the walls
        scalar specularity_;

        //- Wall cohesion over the powder's yield stress, c_w/tau_y
        scalar wallAdhesion_;

        //- Unit normal of the walls (the mesh's empty direction)
        vector normal_;

        //- Each wall's shear stress on the solids [Pa] (written)
        volScalarField tauWall_;


    // Private Member Functions

        //- The walls' normal from the 2D mesh (a fatal error, when active,
        //  on a mesh that is not 2D), and whether the stress is written
        void setNormal();

        //- Read and check the entries
        void readCoeffs(const dictionary& dict);

        //- The field of the phase (a fatal error naming the option if absent)
        const volScalarField& phaseField(const word& name) const;


public:

    //- Runtime type information
    TypeName("frontAndBackWallStress");


    // Constructors

        //- Construct from components
        frontAndBackWallStress
        (
            const word& name,
            const word& modelType,
            const dictionary& dict,
            const fvMesh& mesh
        );

        //- No copy construct
        frontAndBackWallStress(const frontAndBackWallStress&) = delete;

        //- No copy assignment
        void operator=(const frontAndBackWallStress&) = delete;


    //- Destructor
    virtual ~frontAndBackWallStress() = default;


    // Member Functions

        //- The sink coefficient K [kg/m^3/s] at the velocity U (sets the
        //  walls' stress field)
        tmp<volScalarField::Internal> sinkCoeff
        (
            const volScalarField& alpha,
            const volScalarField& rho,
            const volVectorField& U
        );

        //- Add the sink to the phase's momentum equation
        virtual void addSup
        (
            const volScalarField& alpha,
            const volScalarField& rho,
            fvMatrix<vector>& eqn,
            const label fieldi
        );

        //- Refused: the walls act on a phase's momentum equation
        virtual void addSup(fvMatrix<vector>& eqn, const label fieldi);

        //- Refused: the walls act on a phase's momentum equation
        virtual void addSup
        (
            const volScalarField& rho,
            fvMatrix<vector>& eqn,
            const label fieldi
        );

        //- Read the dictionary
        virtual bool read(const dictionary& dict);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace fv
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
