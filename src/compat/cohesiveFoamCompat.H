/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Namespace
    Foam::compat

Description
    The few API differences between ESI OpenFOAM v1912 (Debian's, the
    default platform) and the OpenFOAM Foundation's OpenFOAM-12 that the
    project's closures and function objects meet, behind one spelling that
    compiles against both (issue 17, item 2):

        compat::                        v1912 / OpenFOAM-12
        getOrDefault<T>(dict, k, d)     getOrDefault / lookupOrDefault
        get<T>(dict, k)                 get / lookup<T>
        readEntry(dict, k, val)         readEntry / val = lookup<T>
        findObject<T>(db, name)         findObject / foundObject+lookupObject
        timeName(runTime)               timeName() / name()
        tmpNew<T>(args...)              tmp<T>::New / tmp<T>(new T(args...))
        Enum<E>                         Enum / none (NamedEnum needs the
                                        count and a names[] specialisation)
        findDict(dict, k)               findDict / subDictPtr
        flatOutput(words)               flatOutput / none: "N(a b c)"
        wordRes, regexMatch             wordRes, wordRe::REGEX /
                                        wordReList, regExp
        FatalIOErrorInLookupCompat      FatalIOErrorInLookup / none
        lower(s)                        (the same code on both)
        vSmall                          VSMALL = 1e-300 / VSMALL = DBL_MIN
                                        (2.2e-308): v1912's value on both
        lastSolveConverged(mesh, f)     solverPerformanceDict / Residuals
        typeHeaderOk<T>(io)             io.typeHeaderOk<T>(true) /
                                        typeIOobject<T>(io).headerOk()
        identity(n)                     identity / identityMap
        lookup(table, key, deflt)       table.lookup(key, deflt) / find
        at(table, key, deflt)           table(key, deflt) / insert, []
                                        (the entry, made deflt if missing)
        field(df)                       df.field() / df.primitiveField()
                                        (a DimensionedField's values)
        objectPath<T>(io)               io.objectPath() /
                                        typeIOobject<T>(io).objectPath()
                                        (processor-local for a field)

    The function objects' base class (time(), the function-object state,
    fields()) is compat::fvMeshFunctionObject, fvMeshFunctionObjectCompat.H.

    Which API: ESI's wmake rules define OPENFOAM=<version> (1912 here); the
    Foundation defines no version macro, so its absence selects OpenFOAM-12.
    COHESIVEFOAM_FOUNDATION / COHESIVEFOAM_ESI say which one was chosen.

    compat::Enum on OpenFOAM-12 keeps the v1912 interface the project uses
    (construction from {value, name} pairs, get, getOrDefault, found,
    names, both operator[]) and its error: an unknown name is a FatalIOError
    at the entry, listing the valid names.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef cohesiveFoamCompat_H
#define cohesiveFoamCompat_H

#include "dictionary.H"
#include "objectRegistry.H"
#include "Time.H"
#include "tmp.H"
#include "ListOps.H"
#include "DimensionedField.H"
#include "HashTable.H"

#include <utility>

#include <cctype>
#include <string>

#if defined(OPENFOAM)
    #define COHESIVEFOAM_ESI OPENFOAM
    #include "data.H"
    #include "Enum.H"
    #include "FlatOutput.H"
    #include "wordRes.H"
#else
    #define COHESIVEFOAM_FOUNDATION 1
    #include "Residuals.H"
    #include "wordList.H"
    #include "wordReList.H"
    #include "wordReListMatcher.H"
    #include <initializer_list>
#endif


// * * * * * * * * * * * * * * * * * Macros  * * * * * * * * * * * * * * * * //

//- FatalIOError for the unknown name of a run-time selection: ESI's
//  FatalIOErrorInLookup, and on OpenFOAM-12 the same words ("Unknown <tag>
//  type <name>" and the valid types); append << exit(FatalIOError)
#ifdef COHESIVEFOAM_ESI
    #define FatalIOErrorInLookupCompat(ios, tag, name, table)                 \
        FatalIOErrorInLookup(ios, tag, name, table)
#else
    #define FatalIOErrorInLookupCompat(ios, tag, name, table)                 \
        FatalIOErrorInFunction(ios)                                           \
            << "Unknown " << tag << " type " << name << nl << nl              \
            << "Valid " << tag << " types :" << nl                            \
            << ::Foam::compat::flatOutput((table).sortedToc()) << nl
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace compat
{

#ifdef COHESIVEFOAM_ESI

using Foam::flatOutput;

//- Word patterns (regular expressions or literal words)
using wordRes = Foam::wordRes;

//- The wordRe option of a regular expression
constexpr wordRe::compOption regexMatch = wordRe::REGEX;

#else

//- A list of words written as ESI's flatOutput does, "3(a b c)": one line
//  whatever the length (OpenFOAM-12 breaks short lists of words)
class FlatWords
{
    const UList<word>& list_;

public:

    explicit FlatWords(const UList<word>& list)
    :
        list_(list)
    {}

    //- The list as one line
    std::string str() const
    {
        std::string line(std::to_string(list_.size()) + '(');
        forAll(list_, i)
        {
            line += (i ? " " : "") + list_[i];
        }
        return line + ')';
    }

    friend Ostream& operator<<(Ostream& os, const FlatWords& words)
    {
        return os << words.str().c_str();
    }
};

//- The words of list on one line, "3(a b c)" (valid in one statement: it
//  refers to list)
inline FlatWords flatOutput(const UList<word>& list)
{
    return FlatWords(list);
}

//- Word patterns (regular expressions or literal words), with the match of
//  ESI's wordRes
class wordRes
:
    public wordReList
{
public:

    wordRes() = default;

    wordRes(std::initializer_list<wordRe> list)
    :
        wordReList(list)
    {}

    //- Does any pattern match name?
    bool match(const std::string& name) const
    {
        return wordReListMatcher(*this).match(name);
    }
};

//- The wordRe option of a regular expression
constexpr wordRe::compOption regexMatch = wordRe::compOption::regExp;

#endif


//- v1912's VSMALL, 1e-300, on both platforms: OpenFOAM-12's VSMALL is
//  DBL_MIN (2.2e-308), with which a guard like rho Theta/max(tau_y, VSMALL)
//  overflows (a floating-point exception) where tau_y = 0
constexpr scalar vSmall = 1e-300;


//- Lower-case copy of s (ASCII letters)
inline std::string lower(const std::string& s)
{
    std::string result(s);
    for (char& c : result)
    {
        c = char(std::tolower(static_cast<unsigned char>(c)));
    }
    return result;
}


//- The sub-dictionary key of dict, or nullptr
inline const dictionary* findDict(const dictionary& dict, const word& key)
{
    #ifdef COHESIVEFOAM_ESI
    return dict.findDict(key);
    #else
    return dict.subDictPtr(key);
    #endif
}


//- The entry key of dict as a T, or deflt when there is none
template<class T>
inline T getOrDefault(const dictionary& dict, const word& key, const T& deflt)
{
    #ifdef COHESIVEFOAM_ESI
    return dict.getOrDefault<T>(key, deflt);
    #else
    return dict.lookupOrDefault<T>(key, deflt);
    #endif
}


//- The entry key of dict as a T; FatalIOError when it is missing
template<class T>
inline T get(const dictionary& dict, const word& key)
{
    #ifdef COHESIVEFOAM_ESI
    return dict.get<T>(key);
    #else
    return dict.lookup<T>(key);
    #endif
}


//- Read the mandatory entry key of dict into val
template<class T>
inline void readEntry(const dictionary& dict, const word& key, T& val)
{
    #ifdef COHESIVEFOAM_ESI
    dict.readEntry(key, val);
    #else
    val = dict.lookup<T>(key);
    #endif
}


//- The object name of type Type in db, or nullptr
template<class Type>
inline const Type* findObject(const objectRegistry& db, const word& name)
{
    #ifdef COHESIVEFOAM_ESI
    return db.findObject<Type>(name);
    #else
    return
        db.foundObject<Type>(name)
      ? &db.lookupObject<Type>(name)
      : nullptr;
    #endif
}


//- The name of the current time (its time directory)
inline word timeName(const Time& runTime)
{
    #ifdef COHESIVEFOAM_ESI
    return runTime.timeName();
    #else
    return runTime.name();
    #endif
}


//- Did the last solve of the field fieldName in this time step converge?
//  True when the field has not been solved in it (v1912: the mesh's
//  solverPerformanceDict; OpenFOAM-12: its Residuals)
#ifdef COHESIVEFOAM_ESI
inline bool lastSolveConverged(const data& mesh, const word& fieldName)
{
    const dictionary& perf = mesh.solverPerformanceDict();
    if (!perf.found(fieldName))
    {
        return true;
    }
    const List<SolverPerformance<scalar>> sp(perf.lookup(fieldName));
    return sp.empty() || sp.last().converged();
}
#else
inline bool lastSolveConverged(const polyMesh& mesh, const word& fieldName)
{
    if (!Residuals<scalar>::found(mesh, fieldName))
    {
        return true;
    }
    const DynamicList<SolverPerformance<scalar>>& sp =
        Residuals<scalar>::field(mesh, fieldName);
    return sp.empty() || sp.last().converged();
}
#endif
//- T itself, in a parameter that takes no part in template deduction
template<class T>
struct nonDeduced
{
    typedef T type;
};


//- The value of key in table, or deflt when there is none
template<class T, class Key, class Hash>
inline T lookup
(
    const HashTable<T, Key, Hash>& table,
    const Key& key,
    const typename nonDeduced<T>::type& deflt
)
{
    #ifdef COHESIVEFOAM_ESI
    return table.lookup(key, deflt);
    #else
    const auto iter = table.find(key);
    return iter != table.end() ? *iter : deflt;
    #endif
}


//- The value of key in table, inserted as deflt when there is none
template<class T, class Key, class Hash>
inline T& at
(
    HashTable<T, Key, Hash>& table,
    const Key& key,
    const typename nonDeduced<T>::type& deflt
)
{
    #ifdef COHESIVEFOAM_ESI
    return table(key, deflt);
    #else
    if (!table.found(key))
    {
        table.insert(key, deflt);
    }
    return table[key];
    #endif
}


//- The values of a DimensionedField (OpenFOAM-12's field() is private)
template<class Type, class GeoMesh>
inline const Field<Type>& field(const DimensionedField<Type, GeoMesh>& df)
{
    return df;
}


//- The list 0, 1, ..., n - 1
inline labelList identity(const label n)
{
    #ifdef COHESIVEFOAM_ESI
    return Foam::identity(n);
    #else
    return identityMap(n);
    #endif
}


//- Does io's file exist with a header of class Type?  (v1912 keeps the
//  header read in io, hence not const)
template<class Type>
inline bool typeHeaderOk(IOobject& io)
{
    #ifdef COHESIVEFOAM_ESI
    return io.typeHeaderOk<Type>(true);
    #else
    return typeIOobject<Type>(io).headerOk();
    #endif
}


//- The path of io's file, for an object of class Type (a field's is the
//  processor's own when decomposed)
template<class Type>
inline fileName objectPath(const IOobject& io)
{
    #ifdef COHESIVEFOAM_ESI
    return io.objectPath();
    #else
    return typeIOobject<Type>(io).objectPath();
    #endif
}


//- A new T managed by tmp, constructed from args
template<class T, class... Args>
inline tmp<T> tmpNew(Args&&... args)
{
    #ifdef COHESIVEFOAM_ESI
    return tmp<T>::New(std::forward<Args>(args)...);
    #else
    return tmp<T>(new T(std::forward<Args>(args)...));
    #endif
}


#ifdef COHESIVEFOAM_ESI

template<class EnumType>
using Enum = Foam::Enum<EnumType>;

#else

/*---------------------------------------------------------------------------*\
                            Class Enum Declaration
\*---------------------------------------------------------------------------*/

//- Names of the values of an enumeration, with v1912's Enum interface
template<class EnumType>
class Enum
{
    // Private Data

        wordList names_;

        List<int> values_;


    // Private Member Functions

        //- Index of name in names_, or -1
        label find(const word& name) const
        {
            forAll(names_, i)
            {
                if (names_[i] == name)
                {
                    return i;
                }
            }
            return -1;
        }

        //- Index of e in values_, or -1
        label find(const EnumType e) const
        {
            forAll(values_, i)
            {
                if (values_[i] == int(e))
                {
                    return i;
                }
            }
            return -1;
        }

        //- The names as v1912 writes them, "2(winitzki exact)"
        std::string namesLine() const
        {
            return FlatWords(names_).str();
        }

        //- The value named by the entry key of dict; FatalIOError naming
        //  the entry and the valid names when the name is unknown
        EnumType lookup(const word& key, const dictionary& dict) const
        {
            const word name(dict.lookup<word>(key));
            const label i = find(name);
            if (i < 0)
            {
                FatalIOErrorInFunction(dict)
                    << key << ' ' << name << " is not in enumeration: "
                    << namesLine().c_str() << nl << exit(FatalIOError);
            }
            return EnumType(values_[i]);
        }


public:

    // Constructors

        //- Construct from {value, name} pairs
        explicit Enum
        (
            std::initializer_list<std::pair<EnumType, const char*>> list
        )
        :
            names_(list.size()),
            values_(list.size())
        {
            label i = 0;
            for (const auto& pair : list)
            {
                names_[i] = pair.second;
                values_[i] = int(pair.first);
                ++i;
            }
        }


    // Member Functions

        //- The names, in construction order
        const wordList& names() const
        {
            return names_;
        }

        //- Is name one of the names?
        bool found(const word& name) const
        {
            return find(name) >= 0;
        }

        //- The value named by the entry key of dict (mandatory)
        EnumType get(const word& key, const dictionary& dict) const
        {
            return lookup(key, dict);
        }

        //- The value named by the entry key of dict, deflt when there is
        //  no such entry; an unknown name is still an error
        EnumType getOrDefault
        (
            const word& key,
            const dictionary& dict,
            const EnumType deflt
        ) const
        {
            return dict.found(key) ? lookup(key, dict) : deflt;
        }


    // Member Operators

        //- The value of name; FatalError when it is unknown
        EnumType operator[](const word& name) const
        {
            const label i = find(name);
            if (i < 0)
            {
                FatalErrorInFunction
                    << name << " is not in enumeration: "
                    << namesLine().c_str() << nl << exit(FatalError);
            }
            return EnumType(values_[i]);
        }

        //- The name of e; FatalError when e has no name
        const word& operator[](const EnumType e) const
        {
            const label i = find(e);
            if (i < 0)
            {
                FatalErrorInFunction
                    << "value " << int(e) << " has no name in enumeration: "
                    << namesLine().c_str() << nl << exit(FatalError);
            }
            return names_[i];
        }
};

#endif


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace compat
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
