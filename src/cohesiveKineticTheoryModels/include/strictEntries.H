/*---------------------------------------------------------------------------*\
  cohesiveFoam: cohesive powder fluidization with the two-fluid model
  Copyright (C) 2026 cohesiveFoam contributors
  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)
-------------------------------------------------------------------------------
Namespace
    Foam::strictEntries

Description
    The project's one reader of bounded dictionary entries and its check of
    unknown entries: a value out of range, or an entry the reader does not
    know (a typo), is a FatalIOError that names the entry, its dictionary
    (file and scope) and the valid range or the valid entries, as they are
    enforced.

    Header only (inline), so that every part of the project can use it
    without linking the model library: the cohesion models and the kinetic
    theory (src/cohesiveKineticTheoryModels), the solver
    (applications/solvers/cohesiveTwoPhaseEulerFoam) and the function
    objects (src/functionObjects) add
        -I$(COHESIVEFOAM_DIR)/src/cohesiveKineticTheoryModels/include
    to EXE_INC.

    Notes in dictionaries: every strict dictionary accepts, and ignores, one
    entry named 'notes' (a string, a list or a sub-dictionary: anything),
    for users who keep remarks or spare values next to the entries:
    \verbatim
        GuCoeffs
        {
            N_Bo        960;
            notes
            {
                alphaCoh1   0.5;    // tried on 2026-12-01, too strong
                source      "Table 5";
            }
        }
    \endverbatim
    Any other unknown entry stays an error (a 'notes' sub-dictionary keeps
    the typo check on, a switch that turned it off would not).

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef strictEntries_H
#define strictEntries_H

#include "dictionary.H"
#include "OStringStream.H"
#include "error.H"
#include "Switch.H"
#include "cohesiveFoamCompat.H"

#include <algorithm>
#include <cmath>
#include <limits>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace strictEntries
{

//- The entry every strict dictionary ignores (users' notes)
inline const word& notesKeyword()
{
    static const word key("notes");
    return key;
}


/*---------------------------------------------------------------------------*\
                           Class bounds Declaration
\*---------------------------------------------------------------------------*/

//- An interval of valid values, each end open or closed, either end
//  possibly infinite (unbounded)
class bounds
{
    scalar lower_;
    bool lowerOpen_;
    scalar upper_;
    bool upperOpen_;

public:

    //- Infinity, for an unbounded end
    static scalar inf()
    {
        return std::numeric_limits<scalar>::infinity();
    }

    //- Construct from the ends; open ends exclude the end point
    bounds
    (
        const scalar lower,
        const bool lowerOpen,
        const scalar upper = inf(),
        const bool upperOpen = false
    )
    :
        lower_(lower),
        lowerOpen_(lowerOpen),
        upper_(upper),
        upperOpen_(upperOpen)
    {}

    //- x >= lower
    static bounds atLeast(const scalar lower)
    {
        return bounds(lower, false);
    }

    //- x > lower
    static bounds above(const scalar lower)
    {
        return bounds(lower, true);
    }

    //- x >= lower and finite
    static bounds finiteAtLeast(const scalar lower)
    {
        return bounds(lower, false, inf(), true);
    }

    //- x > lower and finite
    static bounds finiteAbove(const scalar lower)
    {
        return bounds(lower, true, inf(), true);
    }

    //- Is the value inside (never for a NaN)?
    bool contains(const scalar x) const
    {
        return
            (lowerOpen_ ? x > lower_ : x >= lower_)
         && (upperOpen_ ? x < upper_ : x <= upper_);
    }

    //- "key > 0 and key <= 1", "key >= 0", ...; a note follows a bound given by
    //  another entry, e.g. "(alphaMax)"
    string describe
    (
        const word& key,
        const string& lowerNote = "",
        const string& upperNote = ""
    ) const
    {
        OStringStream os;
        const bool hasLower = std::isfinite(lower_);
        const bool hasUpper = std::isfinite(upper_);
        if (hasLower && hasUpper)
        {
            os  << key << (lowerOpen_ ? " > " : " >= ") << lower_
                << lowerNote.c_str() << " and "
                << key << (upperOpen_ ? " < " : " <= ") << upper_
                << upperNote.c_str();
        }
        else if (hasLower)
        {
            os  << key << (lowerOpen_ ? " > " : " >= ") << lower_
                << lowerNote.c_str();
            if (upperOpen_)
            {
                os  << " and finite";
            }
        }
        else if (hasUpper)
        {
            os  << key << (upperOpen_ ? " < " : " <= ") << upper_
                << upperNote.c_str();
        }
        else
        {
            os  << key << " finite";
        }
        return os.str();
    }
};


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

//- FatalIOError unless value (of entry key of dict) is within b.  The
//  notes name entries that set an end, e.g. " (alphaMax)"; the reason, when
//  given, follows the range.
inline void checkRange
(
    const dictionary& dict,
    const word& key,
    const scalar value,
    const bounds& b,
    const string& lowerNote = "",
    const string& upperNote = "",
    const string& reason = ""
)
{
    if (!b.contains(value))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' = " << value << " in "
            << dict.name() << " is out of range: valid is "
            << b.describe(key, lowerNote, upperNote).c_str();
        if (!reason.empty())
        {
            FatalIOError<< " (" << reason.c_str() << ')';
        }
        FatalIOError<< exit(FatalIOError);
    }
}


//- A required scalar entry within b
inline scalar readBounded
(
    const dictionary& dict,
    const word& key,
    const bounds& b,
    const string& reason = ""
)
{
    const scalar value = compat::get<scalar>(dict, key);
    checkRange(dict, key, value, b, "", "", reason);
    return value;
}


//- An optional entry of type Type within b (the default is not checked)
template<class Type>
inline Type readBoundedOptional
(
    const dictionary& dict,
    const word& key,
    const Type deflt,
    const bounds& b,
    const string& reason
)
{
    Type value = deflt;
    if (dict.readIfPresent(key, value))
    {
        checkRange(dict, key, value, b, "", "", reason);
    }
    return value;
}


//- An optional scalar entry within b (the default is not checked)
inline scalar readBounded
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const bounds& b,
    const string& reason = ""
)
{
    return readBoundedOptional<scalar>(dict, key, deflt, b, reason);
}


//- An optional integer entry within b (the default is not checked); a
//  non-integer value is an error of the dictionary's reader
inline label readBoundedLabel
(
    const dictionary& dict,
    const word& key,
    const label deflt,
    const bounds& b,
    const string& reason = ""
)
{
    return readBoundedOptional<label>(dict, key, deflt, b, reason);
}


//- An optional scalar entry within b where an end of b is set by another
//  entry (named by the notes, e.g. " (alphaMin)"): the default is checked
//  too, since the other entry may have moved past it
inline scalar readBoundedBy
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const bounds& b,
    const string& lowerNote,
    const string& upperNote = ""
)
{
    const scalar value = compat::getOrDefault<scalar>(dict, key, deflt);
    checkRange(dict, key, value, b, lowerNote, upperNote);
    return value;
}


//- An optional word entry that names one of the values of an Enum; any
//  other word is a FatalIOError naming the entry, its dictionary and the
//  valid words
template<class EnumType>
inline EnumType readChoice
(
    const dictionary& dict,
    const word& key,
    const compat::Enum<EnumType>& names,
    const EnumType deflt
)
{
    word value;
    if (!dict.readIfPresent(key, value))
    {
        return deflt;
    }
    if (!names.found(value))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' = " << value << " in " << dict.name()
            << " is not valid: valid are ";
        const wordList& valid = names.names();
        forAll(valid, i)
        {
            FatalIOError<< (i ? " or " : "") << valid[i];
        }
        FatalIOError<< exit(FatalIOError);
    }
    return names[value];
}


//- An optional yes/no entry (any word of OpenFOAM's Switch: yes/no,
//  on/off, true/false, y/n, none); any other word is a FatalIOError naming
//  the entry, its dictionary and the valid words in the form of the other
//  checks here (v1912's own reader says "Expected 'true/false', 'on/off'
//  ... found sometimes", the entry only as a suffix of the file's name)
inline bool readSwitch
(
    const dictionary& dict,
    const word& key,
    const bool deflt
)
{
    word value;
    if (!dict.readIfPresent(key, value))
    {
        return deflt;
    }
    const Switch choice(value, true);
    if (!choice.valid())
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' = " << value << " in " << dict.name()
            << " is not valid: valid are yes or no (or on/off, true/false)"
            << exit(FatalIOError);
    }
    return bool(choice);
}


//- Edit distance of two keywords, case-insensitive (for "did you mean")
inline label spellingDistance(const std::string& a, const std::string& b)
{
    const std::string x(compat::lower(a));
    const std::string y(compat::lower(b));

    // Levenshtein, one row at a time
    labelList row(y.size() + 1);
    forAll(row, j)
    {
        row[j] = j;
    }
    for (std::string::size_type i = 1; i <= x.size(); ++i)
    {
        label diagonal = row[0];
        row[0] = i;
        for (std::string::size_type j = 1; j <= y.size(); ++j)
        {
            const label above = row[j];
            row[j] = min
            (
                min(row[j] + 1, row[j-1] + 1),
                diagonal + (x[i-1] == y[j-1] ? 0 : 1)
            );
            diagonal = above;
        }
    }
    return row[y.size()];
}


//- FatalIOError for entries of dict that are neither in valid, nor match
//  patterns (described in the message by patternsNote), nor notesKeyword().
//  what names the reader, e.g. "cohesionModel Gu".
inline void checkKnownEntries
(
    const dictionary& dict,
    const wordList& valid,
    const string& what,
    const compat::wordRes& patterns = compat::wordRes(),
    const string& patternsNote = ""
)
{
    wordList unknown;
    for (const entry& e : dict)
    {
        const word& key = e.keyword();
        if
        (
            key != notesKeyword()
         && std::find(valid.begin(), valid.end(), key) == valid.end()
         && !(patterns.size() && patterns.match(key))
        )
        {
            unknown.append(key);
        }
    }

    if (unknown.empty())
    {
        return;
    }

    FatalIOErrorInFunction(dict)
        << "Unknown " << (unknown.size() == 1 ? "entry " : "entries ");
    forAll(unknown, i)
    {
        FatalIOError<< (i ? ", '" : "'") << unknown[i] << '\'';

        // A near spelling (case, or up to two letters): say which was meant
        label best = 3;
        word meant;
        for (const word& v : valid)
        {
            const label d = spellingDistance(unknown[i], v);
            if (d < best)
            {
                best = d;
                meant = v;
            }
        }
        if (!meant.empty() && 2*best < label(unknown[i].size()))
        {
            FatalIOError<< " (did you mean '" << meant << "'?)";
        }
    }
    FatalIOError
        << " in " << dict.name() << ", which " << what.c_str()
        << " reads: valid entries are " << compat::flatOutput(valid);
    if (!patternsNote.empty())
    {
        FatalIOError<< ", " << patternsNote.c_str();
    }
    FatalIOError
        << " and '" << notesKeyword() << "' (ignored, for your notes)"
        << exit(FatalIOError);
}

} // End namespace strictEntries
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
