#pragma once
//! Reading and writing `*.stewart.json` design files (docs/conventions.md, docs/design-file.md).
//!
//! UTF-8 JSON, `"format": "stewart-designer/design"`, `"version": 1`. Unknown keys are kept and written back;
//! missing optional keys take their documented defaults. Every problem is reported, not only the first:
//! syntax errors with line and column, meaning errors with the JSON path.

#include "stewart/model/validation.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace stewart {

//! The format string and the newest schema version this build reads and writes.
inline constexpr std::string_view kDesignFormat = "stewart-designer/design";
inline constexpr int kDesignVersion = 1;
//! The largest design file read [bytes]: 4 MiB, about a thousand times the study's design with every optional
//! key. A larger file (or text) is refused before it is read whole, naming this limit.
inline constexpr std::uintmax_t kMaxDesignFileBytes = std::uintmax_t{4} << 20;
//! The deepest nesting of arrays and objects read (unknown keys included): 64 levels; a design needs 4.
inline constexpr int kMaxDesignNesting = 64;

//! The kinds of the design file's `components` object (the catalogue kinds, docs/catalogue.md).
inline constexpr std::string_view kComponentKinds[]{"actuators", "sensors", "joints", "materials"};

//! A design as read from a file, with the keys this version does not know kept for writing back.
struct DesignFile {
    Design design;
    //! The whole document as read (known keys are overwritten from `design` on write).
    nlohmann::ordered_json document = nlohmann::ordered_json::object();
};

//! Parse design-file text. `source` names it in problems (a file path, or "<stdin>"). Text longer than
//! kMaxDesignFileBytes, or nested deeper than kMaxDesignNesting, is one problem naming the limit.
Result<DesignFile> parseDesign(std::string_view text, const std::string& source);

//! Read and parse a file; an unreadable file, or one larger than kMaxDesignFileBytes (refused from its size,
//! before reading), is one problem naming it.
Result<DesignFile> readDesignFile(const std::filesystem::path& path);

//! The JSON document for `file` (its unknown keys, then every known key from its design).
nlohmann::ordered_json designToJson(const DesignFile& file);
//! The same for `design` over a file's kept `document` (DesignFile::document), for a caller that keeps the
//! two apart (the GUI's document shares its kept document with the autosave's snapshot).
nlohmann::ordered_json designToJson(const Design& design, const nlohmann::ordered_json& document);

//! Pretty-printed text of `designToJson`, ending in a newline.
std::string serializeDesign(const DesignFile& file);

//! Write atomically: to a temporary file in the same folder, flushed to disk, then renamed over `path`, so a
//! crash mid-save never leaves a corrupt file. `overwrite` false refuses an existing file. Empty on success.
Problems writeDesignFile(const std::filesystem::path& path, const DesignFile& file, bool overwrite = true);

//! Write any text file atomically, with the same guarantees as writeDesignFile.
Problems writeFileAtomically(const std::filesystem::path& path, std::string_view text, bool overwrite = true);

//! Takes one piece of a file's text; false once a write has failed (the producer should stop then).
using TextSink = std::function<bool(std::string_view piece)>;
//! The same, streaming: `produce(sink)` hands the text to `sink` piece by piece, each written at once, so a
//! large file (a 2048 × 2048 map's CSV, 267 MB) is never held whole.
Problems writeFileAtomically(const std::filesystem::path& path,
                             const std::function<void(const TextSink&)>& produce, bool overwrite = true);

} // namespace stewart
