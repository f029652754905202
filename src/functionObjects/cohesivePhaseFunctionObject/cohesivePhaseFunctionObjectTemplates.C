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

    IOobject io(savedFieldIO(name));

    return returnReduce(compat::typeHeaderOk<VolFieldType>(io), andOp<bool>());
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
    IOobject io(savedFieldIO(name));

    if (returnReduce(compat::typeHeaderOk<VolFieldType>(io), andOp<bool>()))
    {
        // The header sets the stream format (ascii or binary)
        autoPtr<ISstream> isPtr
        (
            fileHandler().NewIFstream(compat::objectPath<VolFieldType>(io))
        );
        io.readHeader(isPtr());
        const dictionary fieldDict(isPtr());

        return compat::tmpNew<IntFieldType>
        (
            io,
            mesh_,
            dimensionSet(compat::get<dimensionSet>(fieldDict, "dimensions")),
            Field<Type>("internalField", fieldDict, mesh_.nCells())
        );
    }

    FatalIOErrorInFunction(dict_)
        << "Entry " << entry << " of " << type() << " '" << this->name()
        << "': field " << name << " (" << VolFieldType::typeName
        << ") is neither in the mesh registry nor in time directory "
        << compat::timeName(time())
        << exit(FatalIOError);

    return tmp<IntFieldType>();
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

    IOobject io(savedFieldIO(this->name() + ":" + name));

    if
    (
        restartAllowed()
     && returnReduce(compat::typeHeaderOk<VolFieldType>(io), andOp<bool>())
    )
    {
        Info<< "    " << this->name() << ": restarting from "
            << io.name() << " of time " << compat::timeName(time()) << endl;

        return compat::tmpNew<VolFieldType>(io, mesh_);
    }

    if (stateRequired())
    {
        missingState("field " + io.name());
    }

    io.readOpt() = IOobject::NO_READ;

    return compat::tmpNew<VolFieldType>
    (
        io,
        mesh_,
        dimensioned<Type>(dims, Zero)
    );
}


// ************************************************************************* //
