/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

#include "connectedCells.H"
#include "globalIndex.H"
#include "syncTools.H"
#include "cohesiveFoamCompat.H"

// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

Foam::labelList Foam::functionObjects::connectedCells::regions
(
    const fvMesh& mesh,
    const boolList& mask
)
{
    const label nCells = mesh.nCells();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();

    // Union-find over the internal faces, the root the smallest cell
    labelList parent(compat::identity(nCells));
    const auto find = [&parent](label c)
    {
        while (parent[c] != c)
        {
            parent[c] = parent[parent[c]];
            c = parent[c];
        }
        return c;
    };

    forAll(nei, facei)
    {
        if (mask[own[facei]] && mask[nei[facei]])
        {
            const label a = find(own[facei]);
            const label b = find(nei[facei]);
            if (a != b)
            {
                parent[max(a, b)] = min(a, b);
            }
        }
    }

    // The smallest global cell number of each local piece, at its root
    const globalIndex cellNumbers(nCells);
    labelList rootLabel(nCells, labelMax);
    forAll(mask, celli)
    {
        if (mask[celli])
        {
            const label r = find(celli);
            rootLabel[r] = min(rootLabel[r], cellNumbers.toGlobal(celli));
        }
    }

    labelList cellLabel(nCells, -1);
    const auto update = [&]()
    {
        forAll(mask, celli)
        {
            if (mask[celli])
            {
                cellLabel[celli] = rootLabel[find(celli)];
            }
        }
    };
    update();

    // Min-label propagation over the coupled faces until nothing changes:
    // each pass carries the labels one processor further
    const polyBoundaryMesh& patches = mesh.boundaryMesh();
    bool changed = true;
    while (changed)
    {
        labelList nbrLabel;
        syncTools::swapBoundaryCellList(mesh, cellLabel, nbrLabel);

        changed = false;
        for (const polyPatch& pp : patches)
        {
            if (!pp.coupled())
            {
                continue;
            }
            const labelUList& faceCells = pp.faceCells();
            forAll(faceCells, i)
            {
                const label celli = faceCells[i];
                const label nbr = nbrLabel[pp.start() - nei.size() + i];
                if (cellLabel[celli] >= 0 && nbr >= 0)
                {
                    const label r = find(celli);
                    if (nbr < rootLabel[r])
                    {
                        rootLabel[r] = nbr;
                        changed = true;
                    }
                }
            }
        }
        update();
        reduce(changed, orOp<bool>());
    }

    return cellLabel;
}


Foam::labelHashSet Foam::functionObjects::connectedCells::patchRegions
(
    const fvMesh& mesh,
    const labelList& regionLabels,
    const labelHashSet& patchIDs
)
{
    labelHashSet local;
    for (const label patchi : patchIDs.toc())
    {
        for (const label celli : mesh.boundaryMesh()[patchi].faceCells())
        {
            if (regionLabels[celli] >= 0)
            {
                local.insert(regionLabels[celli]);
            }
        }
    }

    List<labelList> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = local.toc();
    Pstream::gatherList(all);
    Pstream::scatterList(all);

    labelHashSet result;
    for (const labelList& labels : all)
    {
        result.insert(labels);
    }
    return result;
}


// ************************************************************************* //
