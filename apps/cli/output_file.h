#pragma once

#include <string>

namespace mpm::cli {

/// Throws std::runtime_error naming the path unless a file could be written there: its
/// folder exists and is writable, and the path is not a folder. Commands call it before
/// their work, so a run of minutes does not end in "cannot write".
void requireWritable(const std::string& path);

/// Writes `content` to a temporary file beside `path` and renames it into place, so a
/// reader never sees a partial file. Throws std::runtime_error naming the path on failure.
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace mpm::cli
