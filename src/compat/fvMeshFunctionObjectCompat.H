/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Class
    Foam::compat::fvMeshFunctionObject

Description
    compat::outputPrefix() is "postProcessing" on both.

    The function-object base of the project's function objects on both
    APIs (issue 17):

    - v1912: Foam::functionObjects::fvMeshFunctionObject itself (an alias:
      nothing changes there);
    - OpenFOAM-12: the Foundation's fvMeshFunctionObject plus what v1912's
      has and it lacks:

        time()                  v1912's accessor (OpenFOAM-12: time_)
        executeAtStart()        false (v1912 does not execute at the start
                                time; OpenFOAM-12 does by default)
        fields()                OpenFOAM-12's pure virtual: none (the
                                objects read what they need themselves, the
                                internal field only, so foamPostProcess
                                need not construct the fields' boundary
                                conditions)
        foundProperty, getProperty, setProperty, getDict
                                v1912's function-object state
                                (stateFunctionObject), which OpenFOAM-12
                                does not have: the same dictionary, one
                                sub-dictionary per object, in the same file
                                <time>/uniform/functionObjects/
                                functionObjectProperties (per processor
                                directory when decomposed), read from the
                                start time
        writeProperties()       writes that file at the current time (v1912's
                                functionObjectList does it after execute()
                                at write times; OpenFOAM-12's knows nothing
                                of it, so the object calls it then)

    The state dictionary is shared by all objects of a run: one
    registered timeIOdictionary in Time, made by the first object that
    asks for it.  Each object's writeProperties() writes the whole
    dictionary, so the last object to write at a time leaves everyone's
    state in it, as v1912's single write does.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef fvMeshFunctionObjectCompat_H
#define fvMeshFunctionObjectCompat_H

#include "cohesiveFoamCompat.H"
#include "fvMeshFunctionObject.H"

#ifdef COHESIVEFOAM_FOUNDATION
    #include "timeIOdictionary.H"
    #include "writeFile.H"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace compat
{

//- The folder of the function objects' output, "postProcessing"
//  (v1912: functionObject::outputPrefix, OpenFOAM-12: writeFile's)
inline const word& outputPrefix()
{
    #ifdef COHESIVEFOAM_ESI
    return functionObject::outputPrefix;
    #else
    return functionObjects::writeFile::outputPrefix;
    #endif
}


#ifdef COHESIVEFOAM_ESI

using fvMeshFunctionObject = Foam::functionObjects::fvMeshFunctionObject;

#else

/*---------------------------------------------------------------------------*\
                    Class fvMeshFunctionObject Declaration
\*---------------------------------------------------------------------------*/

class fvMeshFunctionObject
:
    public Foam::functionObjects::fvMeshFunctionObject
{
    // Private Member Functions

        //- The run's state dictionary (made and registered on first use,
        //  read from the current time when there is one)
        timeIOdictionary& stateDict() const
        {
            static const word dictName("functionObjectProperties");

            if (!time_.foundObject<timeIOdictionary>(dictName))
            {
                timeIOdictionary* dictPtr = new timeIOdictionary
                (
                    IOobject
                    (
                        dictName,
                        time_.name(),
                        "uniform"/word("functionObjects"),
                        time_,
                        IOobject::READ_IF_PRESENT,
                        IOobject::NO_WRITE
                    )
                );
                dictPtr->store();
            }

            return const_cast<timeIOdictionary&>
            (
                time_.lookupObject<timeIOdictionary>(dictName)
            );
        }

        //- This object's sub-dictionary of the state, or nullptr
        const dictionary* propertyDictPtr() const
        {
            return stateDict().subDictPtr(name());
        }


public:

    // Constructors

        fvMeshFunctionObject
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        )
        :
            Foam::functionObjects::fvMeshFunctionObject(name, runTime, dict)
        {
            // Read the state of the start time now, before the time moves
            stateDict();
        }


    // Member Functions

        //- The time (v1912's accessor)
        const Time& time() const
        {
            return time_;
        }

        //- Never at the start time, as on v1912: every execute() is a
        //  sample, and a restart's start time was the previous run's last
        //  sample (OpenFOAM-12's default, executeAtStart yes, would count
        //  it twice)
        virtual bool executeAtStart() const
        {
            return false;
        }

        //- No fields for foamPostProcess to construct (see above)
        virtual wordList fields() const
        {
            return wordList();
        }

        //- Is there an entry key in this object's state?
        bool foundProperty(const word& key) const
        {
            const dictionary* dictPtr = propertyDictPtr();
            return dictPtr && dictPtr->found(key);
        }

        //- The sub-dictionary key of this object's state into dict
        bool getDict(const word& key, dictionary& dict) const
        {
            const dictionary* dictPtr = propertyDictPtr();
            const dictionary* subPtr =
                dictPtr ? dictPtr->subDictPtr(key) : nullptr;

            if (subPtr)
            {
                dict = *subPtr;
                return true;
            }
            return false;
        }

        //- The entry key of this object's state, deflt when there is none
        template<class Type>
        Type getProperty(const word& key, const Type& deflt = Type()) const
        {
            Type value(deflt);
            const dictionary* dictPtr = propertyDictPtr();
            if (dictPtr)
            {
                dictPtr->readIfPresent(key, value);
            }
            return value;
        }

        //- Set the entry key of this object's state
        template<class Type>
        void setProperty(const word& key, const Type& value)
        {
            timeIOdictionary& state = stateDict();
            if (!state.found(name()))
            {
                state.add(name(), dictionary());
            }
            state.subDict(name()).add(key, value, true);
        }

        //- Write the state dictionary into the current time directory,
        //  with v1912's 16 digits
        void writeProperties() const
        {
            timeIOdictionary& state = stateDict();
            state.instance() = time_.name();

            const unsigned int oldPrecision = IOstream::defaultPrecision(16);
            state.regIOobject::write();
            IOstream::defaultPrecision(oldPrecision);
        }
};

#endif


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace compat
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
