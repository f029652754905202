/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
\*---------------------------------------------------------------------------*/

#include "cohesivePhaseFunctionObject.H"
#include "IFstream.H"

// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

template<class Type>
bool Foam::functionObjects::cohesivePhaseFunctionObject::foundField
(
    const word& name
) const
{
    typedef GeometricField<Type, fvPatchField, volMesh> VolFieldType;
    typedef DimensionedField<Type, volMesh> IntFieldType;

    if
    (
        foundObject<VolFieldType>(name)
     || foundObject<IntFieldType>(name)
    )
    {
        return true;
    }

    IOobject io
    (
        name,
        time().timeName(),
        mesh_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );

    return returnReduce(io.typeHeaderOk<VolFieldType>(true), andOp<bool>());
}


template<class Type>
Foam::tmp<Foam::DimensionedField<Type, Foam::volMesh>>
Foam::functionObjects::cohesivePhaseFunctionObject::getField
(
    const word& name,
    const word& entry
) const
{
    typedef GeometricField<Type, fvPatchField, volMesh> VolFieldType;
    typedef DimensionedField<Type, volMesh> IntFieldType;

    if (foundObject<VolFieldType>(name))
    {
        return tmp<IntFieldType>
        (
            lookupObject<VolFieldType>(name).internalField()
        );
    }

    if (foundObject<IntFieldType>(name))
    {
        return tmp<IntFieldType>(lookupObject<IntFieldType>(name));
    }

    // Not in the registry: read the internal field of the time directory
    IOobject io
    (
        name,
        time().timeName(),
        mesh_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );

    if (returnReduce(io.typeHeaderOk<VolFieldType>(true), andOp<bool>()))
    {
        // The header sets the stream format (ascii or binary)
        autoPtr<ISstream> isPtr(fileHandler().NewIFstream(io.objectPath()));
        io.readHeader(isPtr());
        const dictionary fieldDict(isPtr());

        return tmp<IntFieldType>::New
        (
            io,
            mesh_,
            dimensionSet(fieldDict.get<dimensionSet>("dimensions")),
            Field<Type>("internalField", fieldDict, mesh_.nCells())
        );
    }

    FatalIOErrorInFunction(dict_)
        << "Entry " << entry << " of " << type() << " '" << this->name()
        << "': field " << name << " (" << VolFieldType::typeName
        << ") is neither in the mesh registry nor in time directory "
        << time().timeName()
        << exit(FatalIOError);

    return nullptr;
}


template<class Type>
Foam::tmp<Foam::GeometricField<Type, Foam::fvPatchField, Foam::volMesh>>
Foam::functionObjects::cohesivePhaseFunctionObject::newStateField
(
    const word& name,
    const dimensionSet& dims
) const
{
    typedef GeometricField<Type, fvPatchField, volMesh> VolFieldType;

    IOobject io
    (
        this->name() + ":" + name,
        time().timeName(),
        mesh_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );

    if
    (
        restartAllowed()
     && returnReduce(io.typeHeaderOk<VolFieldType>(true), andOp<bool>())
    )
    {
        Info<< "    " << this->name() << ": restarting from "
            << io.name() << " of time " << time().timeName() << endl;

        return tmp<VolFieldType>::New(io, mesh_);
    }

    if (stateRequired())
    {
        missingState("field " + io.name());
    }

    io.readOpt() = IOobject::NO_READ;

    return tmp<VolFieldType>::New
    (
        io,
        mesh_,
        dimensioned<Type>(dims, Zero)
    );
}


// ************************************************************************* //
