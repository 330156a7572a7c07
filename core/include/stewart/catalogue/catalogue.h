#pragma once
//! Component catalogues (docs/catalogue.md): the actuators, sensors, joints and plate materials a design can
//! be built from, as data. One JSON file per kind (`resources/catalogue/*.json`, the user's folder,
//! `--catalogue DIR`), every figure a quantity with an explicit unit, converted to SI on load
//! (catalogue/quantity_units.h), and a source.
//!
//! Bad data never stops the load: a file that is not a catalogue is skipped whole, an entry with an error is
//! skipped whole (so no half-checked entry can be chosen), and each problem names the file, the entry and the
//! field. Problems that do not make an entry wrong (an unknown key or technology) are warnings.
#include "stewart/catalogue/quantity_units.h"
#include "stewart/support/enum_names.h"
#include "stewart/support/problems.h"

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace stewart::catalogue {

//! Which catalogue an entry belongs to (a file's `kind`).
enum class Kind { Actuators, Sensors, Joints, Materials };
inline constexpr EnumName<Kind> kKindNames[]{{Kind::Actuators, "actuators"},
                                             {Kind::Sensors, "sensors"},
                                             {Kind::Joints, "joints"},
                                             {Kind::Materials, "materials"}};
constexpr std::span<const EnumName<Kind>> enumNames(Kind) {
    return kKindNames;
}

//! The format string and schema version of a catalogue file.
inline constexpr std::string_view kCatalogueFormat = "stewart-designer/catalogue";
inline constexpr int kCatalogueVersion = 1;
//! The largest catalogue file read [bytes] (the shipped ones are under 40 KB).
inline constexpr std::uintmax_t kMaxCatalogueFileBytes = std::uintmax_t{4} << 20;

//! A reference to a document of the file's `sources`: its key and where in it the figure is.
struct SourceRef {
    std::string ref;
    std::string where;
};

//! One figure: a value, a range or a one-sided bound, in SI (docs/catalogue.md "Quantities").
struct Quantity {
    std::optional<double> value; //!< `value` [SI]
    std::optional<double> min;   //!< `min` [SI]
    std::optional<double> max;   //!< `max` [SI]
    Dimension dimension = Dimension::Dimensionless;
    std::string unit;               //!< as written in the file
    std::string note;               //!< conditions, conversions
    std::vector<SourceRef> sources; //!< its own sources; empty = the entry's
    //! The smallest value the figure allows: min, else value, else max (a one-sided figure at its bound)
    //! [SI].
    [[nodiscard]] double low() const { return min ? *min : value ? *value : *max; }
    //! The largest value the figure allows: max, else value, else min [SI].
    [[nodiscard]] double high() const { return max ? *max : value ? *value : *min; }
    [[nodiscard]] bool isRange() const { return min && max; }
};

//! One catalogue entry: a technology class or an example product.
struct Entry {
    Kind kind = Kind::Actuators;
    std::string id;         //!< unique within the kind
    std::string name;       //!< for people
    std::string technology; //!< e.g. `piezoelectric`, `capacitive`, `flexure`, `aluminium`
    std::string level;      //!< `class` or `example`
    std::string class_id;   //!< an example's class, or ""
    std::string measures;   //!< sensors: leg_length, displacement, angle, acceleration, angular_rate
    bool isotropic = true;  //!< materials: false for laminates
    SourceRef source;
    std::map<std::string, Quantity, std::less<>> quantities; //!< by key, in SI
    std::map<std::string, std::string, std::less<>> texts;   //!< drive, vacuum, relative_cost
    std::vector<std::string> needs;
    std::vector<std::string> notes;
    std::string file;      //!< the file it came from
    std::string catalogue; //!< `shipped`, `user`, or the folder given with --catalogue
    //! The quantity `key`, or nullptr.
    [[nodiscard]] const Quantity* quantity(std::string_view key) const;
};

//! A document of a file's `sources`.
struct Source {
    std::string document;
    std::string publisher;
    std::string url;
};

//! Every entry loaded, with what was wrong.
struct Catalogue {
    std::vector<Entry> entries;
    //! Sources by key; a key is qualified by its file's catalogue (`catalogue + ":" + key`) only when two
    //! catalogues define the same key differently, which the shipped ones do not.
    std::map<std::string, Source, std::less<>> sources;
    Problems errors;   //!< a file or an entry skipped
    Problems warnings; //!< loaded, but something is worth a look
    //! The entry of `kind` with `id`, or nullptr.
    [[nodiscard]] const Entry* find(Kind kind, std::string_view id) const;
    //! Entries of one kind, in load order.
    [[nodiscard]] std::vector<const Entry*> ofKind(Kind kind) const;
};

//! Add the catalogue file text `text` (named `file` in problems, from catalogue `origin`) to `catalogue`.
//! An entry whose id is already loaded from another file replaces it (a warning says so); the same id twice
//! in one file is an error for the second.
void addCatalogueText(Catalogue& catalogue, std::string_view text, const std::string& file,
                      const std::string& origin);

//! Add every `*.json` file of `folder` (sorted by name) as catalogue `origin`. A missing folder adds nothing
//! when `required` is false, one error otherwise.
void addCatalogueFolder(Catalogue& catalogue, const std::filesystem::path& folder, const std::string& origin,
                        bool required);

//! The shipped catalogue folder: `<program>/../share/stewart-designer/catalogue` when it exists (installed),
//! else the source tree's resources/catalogue (build tree); empty when neither exists.
std::filesystem::path shippedCatalogueFolder();

//! The user's folder: $XDG_DATA_HOME/stewart-designer/catalogue, else
//! ~/.local/share/stewart-designer/catalogue (empty when neither variable is set).
std::filesystem::path userCatalogueFolder();

//! The folders of a `--catalogue` value: separated by ':', empty parts skipped ("a::b:" is a, b).
std::vector<std::filesystem::path> catalogueFolderList(std::string_view list);

//! The shipped catalogue, then the user's folder, then each of `extra` (`--catalogue DIR`) in order.
Catalogue loadCatalogues(const std::vector<std::filesystem::path>& extra = {});

} // namespace stewart::catalogue
