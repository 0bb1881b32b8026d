// The editions of the CIS 565 scene format (docs/scene-editions.md): what changed from year to
// year, how a file's edition is recognised, and the names `--edition` accepts.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace aperture {

enum class Edition {
    Cis2014,  // 2013 and 2014: 10-line materials, `frame N` keyframes, VIEW direction
    Cis2015,  // 7-line materials, DEPTH, VIEW direction, no frames
    Cis2016,  // 2016-2023: as 2015 but the camera aims at a LOOKAT point
    Json,     // 2024 on: scenes/cornell.json, named materials
};

/// The edition and the evidence it was recognised by, for the note a load prints.
struct EditionGuess {
    Edition edition = Edition::Cis2014;
    std::string reason;  // "7-line materials and LOOKAT: the 2016-2023 edition"
    bool forced = false;
};

/// "2014" for Cis2014 and so on: the name `--edition` takes and notes print.
std::string_view EditionName(Edition edition);
/// "the 2016-2023 edition", for messages.
std::string EditionTitle(Edition edition);

/// `--edition` values: 2013 and 2014 (the same reader), 2015, 2016 (also 2016-2023 and any
/// year 2017 to 2023), json (also 2024, 2025, 2026). nullopt for anything else.
std::optional<Edition> ParseEditionName(std::string_view name);
/// What ParseEditionName accepts, for usage messages.
extern const char* const kEditionChoices;

/// Recognises the edition of scene text from what only one edition has: a `.json` name or a
/// leading `{` is JSON; a LOOKAT line is 2016 on; `frame` lines or the 2014-only material keys
/// (SCATTER, ABSCOEFF, RSCTCOEFF) are 2014; VIEW without them is 2015. Text with none of
/// these reads as 2014, the edition Aperture was written for.
EditionGuess DetectEdition(std::string_view text, std::string_view fileName);

}  // namespace aperture
