/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

#include "agglomerates.H"
#include "strictEntries.H"
#include "addToRunTimeSelectionTable.H"
#include "connectedCells.H"
#include "syncTools.H"
#include "wallPolyPatch.H"
#include "IOdictionary.H"
#include "mathematicalConstants.H"

#include <algorithm>
#include <limits>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(agglomerates, 0);
    addToRunTimeSelectionTable(functionObject, agglomerates, dictionary);
}
}


const Foam::compat::Enum<Foam::functionObjects::agglomerates::criterion>
Foam::functionObjects::agglomerates::criterionNames
({
    { criterion::tensile, "tensile" },
    { criterion::Rtau, "Rtau" },
});


const Foam::compat::Enum<Foam::functionObjects::agglomerates::location>
Foam::functionObjects::agglomerates::locationNames
({
    { location::wall, "wall" },
    { location::surface, "surface" },
    { location::bubbleCap, "bubbleCap" },
    { location::emulsion, "emulsion" },
});


namespace
{

// Overlaps within this relative difference are ties (the sums of a region
// over processors come in another order than in serial)
const Foam::scalar tieTol = 1e-9;

bool keyLess(const Foam::scalar* a, const Foam::scalar* b)
{
    for (Foam::label i = 0; i < 4; ++i)
    {
        if (a[i] < b[i]) return true;
        if (a[i] > b[i]) return false;
    }
    return false;
}


// One region's part on a processor, or the whole region once merged; sent
// between processors as nRecord scalars in the order of pack()
struct regionRecord
{
    //- Scalars per record
    static const Foam::label nRecord = 13;

    //- Global label of the region
    Foam::scalar globalLabel = 0;

    //- Volume and solids volume sum(eps_s V)
    Foam::scalar V = 0;
    Foam::scalar Vs = 0;

    //- sum(V C), the numerator of the centroid
    Foam::scalar VC[3] = {0, 0, 0};

    //- 1 when a cell is on a wall, when a cell has a dilute cell below
    Foam::scalar wall = 0;
    Foam::scalar cap = 0;

    //- Highest cell centre along the up direction
    Foam::scalar hTop = -Foam::GREAT;

    //- Rounded (h, x, y, z) of the lowest cell: the region's order
    Foam::scalar lowest[4] =
        {Foam::GREAT, Foam::GREAT, Foam::GREAT, Foam::GREAT};

    //- Add another part of the same region
    void merge(const regionRecord& part)
    {
        V += part.V;
        Vs += part.Vs;
        for (int d = 0; d < 3; ++d)
        {
            VC[d] += part.VC[d];
        }
        wall = Foam::max(wall, part.wall);
        cap = Foam::max(cap, part.cap);
        hTop = Foam::max(hTop, part.hTop);
        if (keyLess(part.lowest, lowest))
        {
            std::copy(part.lowest, part.lowest + 4, lowest);
        }
    }

    //- Append the nRecord scalars to \p list
    void pack(Foam::DynamicList<Foam::scalar>& list) const
    {
        list.append(globalLabel);
        list.append(V);
        list.append(Vs);
        list.append(VC[0]);
        list.append(VC[1]);
        list.append(VC[2]);
        list.append(wall);
        list.append(cap);
        list.append(hTop);
        list.append(lowest[0]);
        list.append(lowest[1]);
        list.append(lowest[2]);
        list.append(lowest[3]);
    }

    //- The record of the nRecord scalars from \p s on
    static regionRecord unpack(const Foam::scalar* s)
    {
        regionRecord r;
        r.globalLabel = s[0];
        r.V = s[1];
        r.Vs = s[2];
        std::copy(s + 3, s + 6, r.VC);
        r.wall = s[6];
        r.cap = s[7];
        r.hTop = s[8];
        std::copy(s + 9, s + 13, r.lowest);
        return r;
    }

    //- The volume-weighted centroid
    Foam::vector centroid() const
    {
        return Foam::vector(VC[0]/V, VC[1]/V, VC[2]/V);
    }
};

bool clearlyGreater(const Foam::scalar a, const Foam::scalar b)
{
    return a > b + tieTol*Foam::max(Foam::mag(a), Foam::mag(b));
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::functionObjects::agglomerates::readDp
(
    const dictionary& dict
) const
{
    if (dict.found("dp"))
    {
        return strictEntries::readBounded
        (
            dict, "dp", strictEntries::bounds::finiteAbove(0)
        );
    }

    IOobject io
    (
        "phaseProperties",
        time().constant(),
        mesh_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );

    if (compat::typeHeaderOk<IOdictionary>(io))
    {
        const IOdictionary props(io);
        const dictionary* phaseDict = compat::findDict(props, phaseName_);
        if
        (
            phaseDict
         && phaseDict->lookupOrDefault<word>("diameterModel", "") == "constant"
        )
        {
            const dictionary& coeffs = phaseDict->subDict("constantCoeffs");
            const scalar d = coeffs.lookupOrDefault<scalar>("d", -1);
            if (d > 0)
            {
                return d;
            }
        }
    }

    FatalIOErrorInFunction(dict)
        << "Entry dp of " << type() << " '" << name() << "' is missing and"
        << " constant/phaseProperties gives no constant diameter d > 0 of"
        << " phase " << phaseName_ << ": give dp (particle diameter [m],"
        << " valid range (0, " << GREAT << "])"
        << exit(FatalIOError);

    return 0;
}


Foam::scalarList Foam::functionObjects::agglomerates::sizeEdges() const
{
    scalarList edges(nSizeBins_ + 2);
    const scalar ratio = pow(sizeMax_/sizeMin_, 1.0/nSizeBins_);
    edges[0] = sizeMin_;
    for (label k = 1; k <= nSizeBins_; ++k)
    {
        edges[k] = edges[k - 1]*ratio;
    }
    edges[nSizeBins_] = sizeMax_;
    edges[nSizeBins_ + 1] = std::numeric_limits<scalar>::infinity();
    return edges;
}


Foam::boolList Foam::functionObjects::agglomerates::candidates
(
    const scalarField& alpha
) const
{
    scalarField crit;

    if (criterion_ == criterion::tensile)
    {
        const tmp<volScalarField::Internal> tpT
        (
            getField<scalar>(pTensileName_, "pTensile")
        );
        const tmp<volScalarField::Internal> tpC
        (
            getField<scalar>(pCompressiveName_, "pCompressive")
        );
        crit = compat::field(tpT()) + compat::field(tpC());
    }
    else
    {
        crit = compat::field(Rtau_.field(*this)()) - 1;
    }

    boolList mask(alpha.size());
    forAll(mask, celli)
    {
        mask[celli] = alpha[celli] >= alphaMin_ && crit[celli] < 0;
    }
    return mask;
}


Foam::scalar Foam::functionObjects::agglomerates::equivalentDiameter
(
    const scalar V
) const
{
    if (mesh_.nSolutionD() == 2)
    {
        // One cell thick: the circle of the region's area in the plane
        const Vector<label>& dirs = mesh_.geometricD();
        const vector span(mesh_.bounds().span());
        scalar thickness = 0;
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            if (dirs[d] < 0)
            {
                thickness = span[d];
            }
        }
        if (thickness > compat::vSmall)
        {
            return sqrt(4*V/(constant::mathematical::pi*thickness));
        }
    }

    return cbrt(6*V/constant::mathematical::pi);
}


Foam::scalar Foam::functionObjects::agglomerates::surfaceHeight
(
    const scalarField& alpha,
    const vector& up
) const
{
    const label nBins = 1000;
    const pointField corners(mesh_.bounds().points());
    const scalarField hCorners(corners & up);
    const scalar hMin = min(hCorners);
    const scalar hMax = max(hCorners);
    const scalar dh = (hMax - hMin)/nBins;

    scalarList solids(nBins, Zero);
    const scalarField h(mesh_.C().primitiveField() & up);
    const scalarField& V = mesh_.V();
    forAll(h, celli)
    {
        const label bini =
            max(0, min(label((h[celli] - hMin)/dh), nBins - 1));
        solids[bini] += alpha[celli]*V[celli];
    }
    reduceList(solids);

    const scalar target = surfaceQuantile_*sum(solids);
    scalar cumulative = 0;
    forAll(solids, bini)
    {
        if (solids[bini] > 0 && cumulative + solids[bini] >= target)
        {
            const scalar f = (target - cumulative)/solids[bini];
            return hMin + (bini + f)*dh;
        }
        cumulative += solids[bini];
    }
    return hMax;
}


void Foam::functionObjects::agglomerates::writeIdField() const
{
    volScalarField ids
    (
        IOobject
        (
            "agglomerateID",
            compat::timeName(time()),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        trackIDPtr_()
    );
    ids.write();
}


void Foam::functionObjects::agglomerates::locationFlags
(
    const boolList& mask,
    const scalarField& alpha,
    const vector& up,
    boolList& wallCell,
    boolList& capCell
) const
{
    const vectorField& C = mesh_.C().primitiveField();
    wallCell = mask;
    wallCell = false;
    capCell = wallCell;

    const auto below = [&up](const vector& d)
    {
        return (d & up) < -0.5*mag(d);
    };
    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();
    forAll(nei, facei)
    {
        const label o = own[facei];
        const label n = nei[facei];
        const vector d(C[n] - C[o]);
        if (mask[o] && alpha[n] < bubbleAlpha_ && below(d))
        {
            capCell[o] = true;
        }
        if (mask[n] && alpha[o] < bubbleAlpha_ && below(-d))
        {
            capCell[n] = true;
        }
    }

    scalarList nbrAlpha;
    syncTools::swapBoundaryCellList(mesh_, alpha, nbrAlpha);
    pointField nbrC;
    syncTools::swapBoundaryCellPositions(mesh_, C, nbrC);

    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        const labelUList& faceCells = pp.faceCells();
        const bool wall = isA<wallPolyPatch>(pp);
        forAll(faceCells, i)
        {
            const label celli = faceCells[i];
            const label bFacei = pp.start() - nei.size() + i;
            if (!mask[celli])
            {
                continue;
            }
            if (wall)
            {
                wallCell[celli] = true;
            }
            else if
            (
                pp.coupled()
             && nbrAlpha[bFacei] < bubbleAlpha_
             && below(nbrC[bFacei] - C[celli])
            )
            {
                capCell[celli] = true;
            }
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::agglomerates::agglomerates
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    cohesivePhaseFunctionObject(name, runTime, dict),
    criterion_(criterion::tensile),
    Rtau_(),
    alphaMin_(0.3),
    bubbleAlpha_(0.2),
    surfaceQuantile_(0.95),
    dp_(1),
    nSizeBins_(40),
    sizeMin_(1),
    sizeMax_(1000),
    writeField_(false),
    writeRegions_(true),
    nextId_(1),
    nEnded_(0),
    sumLifetime_(0)
{
    read(dict);

    trackIDPtr_.reset(newStateField<scalar>("trackID", dimless).ptr());

    if (restartAllowed() && foundProperty("nextId"))
    {
        const scalarList counts(getProperty<scalarList>("sizeCounts"));
        if (counts.size() != sizeCounts_.size())
        {
            FatalIOErrorInFunction(dict)
                << "Entry nSizeBins = " << nSizeBins_ << " of " << type()
                << " '" << this->name() << "' differs from the "
                << counts.size() - 2 << " bins of the stored state: keep it"
                << " or set restartOnRestart true"
                << exit(FatalIOError);
        }
        sizeCounts_ = counts;
        nextId_ = getProperty<label>("nextId");
        nSamples_ = getProperty<scalar>("nSamples");
        liveIds_ = getProperty<labelList>("liveIds");
        liveBorn_ = getProperty<scalarList>("liveBorn");
        liveLastSeen_ = getProperty<scalarList>("liveLastSeen");
        liveSamples_ = getProperty<scalarList>("liveSamples");
        liveMaxD_ = getProperty<scalarList>("liveMaxD");
        nEnded_ = getProperty<scalar>("nEnded");
        sumLifetime_ = getProperty<scalar>("sumLifetime");

        Info<< "    " << this->name() << ": restarting with "
            << nSamples_ << " samples, " << liveIds_.size()
            << " live agglomerates" << endl;
    }
    else if (stateRequired())
    {
        missingState
        (
            "entry nextId of uniform/functionObjects/functionObjectProperties"
        );
    }
}


// * * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

bool Foam::functionObjects::agglomerates::read(const dictionary& dict)
{
    cohesivePhaseFunctionObject::read(dict);

    checkKnownEntries
    (
        dict,
        wordList
        ({
            "criterion", "pTensile", "pCompressive", "Rtau", "tauShear",
            "tauYield", "alphaMin", "bubbleAlpha", "surfaceQuantile", "dp",
            "nSizeBins", "sizeMin", "sizeMax", "writeField", "writeRegions"
        })
    );

    criterion_ = strictEntries::readChoice
    (
        dict, "criterion", criterionNames, criterion::tensile
    );
    pTensileName_ = fieldName(dict, "pTensile");
    pCompressiveName_ = fieldName(dict, "pCompressive");
    Rtau_.read(*this, dict);

    {
        using namespace strictEntries;

        alphaMin_ =
            readBounded(dict, "alphaMin", 0.3, bounds(0, true, 1, false));
        bubbleAlpha_ = readBoundedBy
        (
            dict, "bubbleAlpha", 0.2, bounds(0, false, alphaMin_, false),
            "", " (alphaMin)"
        );
        surfaceQuantile_ = readBounded
        (
            dict, "surfaceQuantile", 0.95, bounds(0, true, 1, false)
        );
        nSizeBins_ = readBoundedLabel
        (
            dict, "nSizeBins", 40, bounds(1, false, 1e4, false)
        );
        sizeMin_ = readBounded(dict, "sizeMin", 1, bounds::finiteAbove(0));
        sizeMax_ = readBoundedBy
        (
            dict, "sizeMax", 1000, bounds(sizeMin_, true, bounds::inf(), true),
            " (sizeMin)"
        );
    }
    writeField_ = strictEntries::readSwitch(dict, "writeField", false);
    writeRegions_ = strictEntries::readSwitch(dict, "writeRegions", true);
    dp_ = readDp(dict);

    if (sizeCounts_.size() != nSizeBins_ + 2)
    {
        sizeCounts_.setSize(nSizeBins_ + 2);
        sizeCounts_ = 0;
    }

    return true;
}


void Foam::functionObjects::agglomerates::sample()
{
    const tmp<volScalarField::Internal> talpha
    (
        getField<scalar>(alphaName_, "phase")
    );
    const scalarField& alpha = talpha();
    const scalarField& V = mesh_.V();
    const vectorField& C = mesh_.C().primitiveField();
    const vector up(upDirection());
    const scalar t = time().value();
    const boolList mask(candidates(alpha));
    const labelList region(connectedCells::regions(mesh_, mask));

    // Cells on a wall, cells with a dilute face neighbour below
    boolList wallCell;
    boolList capCell;
    locationFlags(mask, alpha, up, wallCell, capCell);

    // This processor's part of each region, and its overlaps with the
    // identities of the previous sample
    const scalarField& prevId = trackIDPtr_->primitiveField();
    const scalar tol = 1e-6*mag(mesh_.bounds().span());
    const auto rounded = [tol](const scalar x)
    {
        return std::round(x/tol);
    };

    Map<label> localIndex;
    DynamicList<regionRecord> records;
    List<Map<scalar>> overlaps;
    forAll(region, celli)
    {
        if (region[celli] < 0)
        {
            continue;
        }
        label k = compat::lookup(localIndex, region[celli], -1);
        if (k < 0)
        {
            k = localIndex.size();
            localIndex.insert(region[celli], k);
            overlaps.append(Map<scalar>());
            records.append(regionRecord());
            records[k].globalLabel = scalar(region[celli]);
        }
        regionRecord& r = records[k];
        const scalar h = C[celli] & up;
        r.V += V[celli];
        r.Vs += alpha[celli]*V[celli];
        for (direction d = 0; d < 3; ++d)
        {
            r.VC[d] += V[celli]*C[celli][d];
        }
        r.wall = max(r.wall, scalar(wallCell[celli]));
        r.cap = max(r.cap, scalar(capCell[celli]));
        r.hTop = max(r.hTop, h);
        const scalar key[4] =
        {
            rounded(h),
            rounded(C[celli].x()),
            rounded(C[celli].y()),
            rounded(C[celli].z())
        };
        if (keyLess(key, r.lowest))
        {
            std::copy(key, key + 4, r.lowest);
        }

        const label j = label(prevId[celli] + 0.5);
        if (j > 0)
        {
            compat::at(overlaps[k], j, 0) += V[celli];
        }
    }

    // Overlap triples (global label, identity, volume)
    DynamicList<scalar> overlapRecords;
    // (toc(): the tables' own order, as their iterators, on both APIs)
    for (const label g : localIndex.toc())
    {
        const Map<scalar>& overlapsOfg = overlaps[localIndex[g]];
        for (const label j : overlapsOfg.toc())
        {
            overlapRecords.append(scalar(g));
            overlapRecords.append(scalar(j));
            overlapRecords.append(overlapsOfg[j]);
        }
    }

    // Every processor gets everything and takes the same decisions, so
    // that the state (identities, live list) is the same everywhere
    List<scalarList> allRecords(Pstream::nProcs());
    {
        DynamicList<scalar> packed(regionRecord::nRecord*records.size());
        for (const regionRecord& r : records)
        {
            r.pack(packed);
        }
        allRecords[Pstream::myProcNo()] = packed;
    }
    Pstream::gatherList(allRecords);
    Pstream::scatterList(allRecords);
    List<scalarList> allOverlaps(Pstream::nProcs());
    allOverlaps[Pstream::myProcNo()] = overlapRecords;
    Pstream::gatherList(allOverlaps);
    Pstream::scatterList(allOverlaps);

    // Merge the parts of each region
    Map<label> regionOf;
    DynamicList<regionRecord> merged;
    for (const scalarList& recs : allRecords)
    {
        for (label s = 0; s < recs.size(); s += regionRecord::nRecord)
        {
            const regionRecord part(regionRecord::unpack(&recs[s]));
            const label g = label(part.globalLabel);
            const label k = compat::lookup(regionOf, g, -1);
            if (k < 0)
            {
                regionOf.insert(g, merged.size());
                merged.append(part);
            }
            else
            {
                merged[k].merge(part);
            }
        }
    }

    const label nRegions = regionOf.size();
    labelList order(compat::identity(nRegions));
    std::stable_sort
    (
        order.begin(),
        order.end(),
        [&merged](const label a, const label b)
        {
            return keyLess(merged[a].lowest, merged[b].lowest);
        }
    );
    // Region index of each merged region
    labelList indexOf(nRegions);
    forAll(order, i)
    {
        indexOf[order[i]] = i;
    }

    List<Map<scalar>> overlap(nRegions);
    for (const scalarList& recs : allOverlaps)
    {
        for (label s = 0; s < recs.size(); s += 3)
        {
            const label i = indexOf[regionOf[label(recs[s])]];
            compat::at(overlap[i], label(recs[s + 1]), 0) += recs[s + 2];
        }
    }

    // Parents: the identity each region overlaps most
    labelList parent(nRegions, 0);
    forAll(overlap, i)
    {
        scalar best = 0;
        for (const label j : overlap[i].sortedToc())
        {
            if (parent[i] == 0 || clearlyGreater(overlap[i][j], best))
            {
                parent[i] = j;
                best = overlap[i][j];
            }
        }
    }

    // An identity goes to the claimant that overlaps it most
    Map<label> heir;
    forAll(parent, i)
    {
        const label j = parent[i];
        if (j == 0)
        {
            continue;
        }
        const label other = compat::lookup(heir, j, -1);
        if (other < 0 || clearlyGreater(overlap[i][j], overlap[other][j]))
        {
            heir.set(j, i);
        }
    }

    // Identities of the regions
    Map<label> liveIndex;
    forAll(liveIds_, k)
    {
        liveIndex.insert(liveIds_[k], k);
    }

    labelList ids(nRegions);
    wordList origin(nRegions);
    scalarList diameters(nRegions);
    label nBorn = 0;
    for (label i = 0; i < nRegions; ++i)
    {
        diameters[i] = equivalentDiameter(merged[order[i]].V)/dp_;

        const label j = parent[i];
        if (j > 0 && compat::lookup(heir, j, -1) == i && liveIndex.found(j))
        {
            ids[i] = j;
            origin[i] = "continued";
        }
        else
        {
            ids[i] = nextId_++;
            origin[i] = (j > 0 ? "split" : "new");
            ++nBorn;
        }
    }

    // The identities that end, then the new live list
    DynamicList<label> endedIds;
    DynamicList<scalar> endedLifetimes;
    {
        Map<label> inherited;
        forAll(ids, i)
        {
            inherited.insert(ids[i], i);
        }
        labelHashSet overlapped;
        for (const Map<scalar>& ov : overlap)
        {
            overlapped.insert(ov.toc());
        }

        labelList newIds(nRegions);
        scalarList newBorn(nRegions);
        scalarList newLastSeen(nRegions, t);
        scalarList newSamples(nRegions, scalar(1));
        scalarList newMaxD(diameters);

        autoPtr<OFstream>& os = lifetimesPtr_;
        if (Pstream::master() && !os.valid())
        {
            os = newFile
            (
                "lifetimes.dat",
                "time id born lastSeen lifetime nSamples maxD_dp cause"
            );
        }

        forAll(liveIds_, k)
        {
            const label j = liveIds_[k];
            if (inherited.found(j))
            {
                continue;
            }
            const scalar lifetime = t - liveBorn_[k];
            endedIds.append(j);
            endedLifetimes.append(lifetime);
            nEnded_ += 1;
            sumLifetime_ += lifetime;
            if (os.valid())
            {
                os()<< compat::timeName(time()) << ' ' << j << ' '
                    << liveBorn_[k]
                    << ' ' << liveLastSeen_[k] << ' ' << lifetime << ' '
                    << liveSamples_[k] << ' ' << liveMaxD_[k] << ' '
                    << (overlapped.found(j) ? "merged" : "vanished")
                    << endl;
            }
        }

        forAll(ids, i)
        {
            newIds[i] = ids[i];
            newBorn[i] = t;
            if (origin[i] == "continued")
            {
                const label k = liveIndex[ids[i]];
                newBorn[i] = liveBorn_[k];
                newSamples[i] = liveSamples_[k] + 1;
                newMaxD[i] = max(liveMaxD_[k], diameters[i]);
            }
        }

        liveIds_.transfer(newIds);
        liveBorn_.transfer(newBorn);
        liveLastSeen_.transfer(newLastSeen);
        liveSamples_.transfer(newSamples);
        liveMaxD_.transfer(newMaxD);
    }

    // The per-cell identities of this sample
    {
        scalarField& track = trackIDPtr_->primitiveFieldRef();
        forAll(region, celli)
        {
            track[celli] =
                region[celli] < 0
              ? 0
              : ids[indexOf[regionOf[region[celli]]]];
        }
    }

    // postProcess: every selected time gets its field (ParaView)
    if (postProcess && writeField_)
    {
        writeIdField();
    }

    // Size distribution of this sample and pooled
    const scalarList edges(sizeEdges());
    scalarList counts(edges.size(), Zero);
    for (const scalar d : diameters)
    {
        label bini = 0;
        while (d > edges[bini] && bini < edges.size() - 1)
        {
            ++bini;
        }
        counts[bini] += 1;
        sizeCounts_[bini] += 1;
    }

    // Totals and the time series
    const scalar hSurface = surfaceHeight(alpha, up);
    const scalar solidsTotal = gSum(alpha*V);
    const scalar volumeTotal = gSum(V);
    scalarList nLocation(4, Zero);
    scalar Vsum = 0;
    scalar Vssum = 0;
    wordList where(nRegions);
    for (label i = 0; i < nRegions; ++i)
    {
        const regionRecord& r = merged[order[i]];
        Vsum += r.V;
        Vssum += r.Vs;
        location l = location::emulsion;
        if (r.wall > 0)
        {
            l = location::wall;
        }
        else if (r.hTop >= hSurface)
        {
            l = location::surface;
        }
        else if (r.cap > 0)
        {
            l = location::bubbleCap;
        }
        where[i] = locationNames[l];
        nLocation[label(l)] += 1;
    }

    nSamples_ += 1;

    const scalar solidsFraction =
        solidsTotal > compat::vSmall ? Vssum/solidsTotal : 0;
    const scalar meanD = nRegions ? sum(diameters)/nRegions : 0;

    const scalarList values
    ({
        scalar(nRegions),
        solidsFraction,
        volumeTotal > compat::vSmall ? Vsum/volumeTotal : 0,
        meanD,
        nRegions ? max(diameters) : 0,
        nLocation[0],
        nLocation[1],
        nLocation[2],
        nLocation[3],
        scalar(nBorn),
        scalar(endedIds.size()),
        nEnded_ > 0 ? sumLifetime_/nEnded_ : 0,
        nEnded_,
        hSurface
    });

    Log << type() << ' ' << name() << ": " << nRegions
        << " agglomerates holding " << solidsFraction
        << " of the solids, mean d " << meanD << " d_p, " << nBorn
        << " born, " << endedIds.size()
        << " ended" << endl;

    writeSeries
    (
        "agglomerates.dat",
        "time count solidsFraction volumeFraction meanD_dp maxD_dp nWall"
        " nSurface nBubbleCap nEmulsion nBorn nEnded meanLifetime"
        " nEndedTotal surfaceHeight",
        values
    );

    if (!Pstream::master())
    {
        return;
    }

    if (writeRegions_ && !regionsPtr_.valid())
    {
        regionsPtr_ = newFile
        (
            "regions.dat",
            "time index id volume solidsVolume d_mm d_dp alphaMean cx cy cz"
            " location origin parent"
        );
    }
    for (label i = 0; writeRegions_ && i < nRegions; ++i)
    {
        const regionRecord& r = merged[order[i]];
        const vector centroid(r.centroid());
        regionsPtr_()
            << compat::timeName(time()) << ' ' << i << ' ' << ids[i]
            << ' ' << r.V
            << ' ' << r.Vs << ' ' << 1e3*diameters[i]*dp_ << ' '
            << diameters[i] << ' ' << r.Vs/r.V << ' ' << centroid.x()
            << ' ' << centroid.y() << ' ' << centroid.z() << ' ' << where[i]
            << ' ' << origin[i] << ' ' << parent[i] << nl;
    }
    if (writeRegions_)
    {
        regionsPtr_().flush();
    }

    if (!sizePtr_.valid())
    {
        OStringStream header;
        header << "time";
        for (const scalar e : edges)
        {
            if (e < GREAT)
            {
                header << ' ' << e;
            }
            else
            {
                header << " inf";
            }
        }
        sizePtr_ = newFile("sizeDistribution.dat", header.str());
    }
    OFstream& os = sizePtr_();
    os  << compat::timeName(time());
    scalar cumulative = 0;
    for (const scalar c : counts)
    {
        cumulative += c;
        os  << ' ' << (nRegions ? cumulative/nRegions : 0);
    }
    os  << endl;
}


void Foam::functionObjects::agglomerates::writeState()
{
    setPreciseProperty("nSamples", nSamples_);
    setPreciseProperty("nextId", nextId_);
    setPreciseProperty("liveIds", liveIds_);
    setPreciseProperty("liveBorn", liveBorn_);
    setPreciseProperty("liveLastSeen", liveLastSeen_);
    setPreciseProperty("liveSamples", liveSamples_);
    setPreciseProperty("liveMaxD", liveMaxD_);
    setPreciseProperty("sizeCounts", sizeCounts_);
    setPreciseProperty("nEnded", nEnded_);
    setPreciseProperty("sumLifetime", sumLifetime_);

    volScalarField& track = trackIDPtr_();
    track.instance() = compat::timeName(time());
    writeStateField(track);

    if (writeField_)
    {
        writeIdField();
    }

    autoPtr<OFstream> osPtr
    (
        newFile("sizeCDF.dat", "dByDp_upper count CDF")
    );
    if (osPtr.valid())
    {
        writeHistogram(osPtr(), sizeEdges(), sizeCounts_);
    }
}


// ************************************************************************* //
