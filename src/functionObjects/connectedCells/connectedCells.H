/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::connectedCells

Description
    The connected regions of the cells a mask selects, two cells being
    connected when they share a face, also across processor (and cyclic)
    boundaries: the one labelling of agglomerates (dense tensile regions) and
    of fluidizationRegime's gas channel (lean regions from the distributor
    to the freeboard).

    Parallel = serial.  A union-find over the internal faces of each
    processor, then min-label propagation of the global cell numbers
    (globalIndex) over the coupled faces until no label changes anywhere.
    A region's label is the smallest global cell number that reached it;
    the labels are comparable across processors (the same region has the
    same label on every processor it spans), not across decompositions
    (the decomposed cell order differs from the serial one).

SourceFiles
    connectedCells.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_connectedCells_H
#define functionObjects_connectedCells_H

#include "fvMesh.H"
#include "boolList.H"
#include "labelList.H"
#include "HashSet.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                       Class connectedCells Declaration
\*---------------------------------------------------------------------------*/

class connectedCells
{
public:

    //- The region label of every cell: -1 where mask is false, else the
    //  region's label (a global cell number).  Collective.
    static labelList regions(const fvMesh& mesh, const boolList& mask);

    //- The labels that regions gives the cells next to the given patches,
    //  gathered from every processor (the same set on all).  Collective.
    static labelHashSet patchRegions
    (
        const fvMesh& mesh,
        const labelList& regionLabels,
        const labelHashSet& patchIDs
    );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
