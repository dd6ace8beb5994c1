#pragma once

#include <string>
#include <string_view>

namespace gw {

// Writes `bytes` to `path` as one step: into a temporary file created exclusively beside it
// (mkstemp: a name nobody else has, never a link someone planted), then renamed over `path`. A
// killed run leaves only `.NAME.gwdebug-tmp-XXXXXX`, which the next write of NAME removes once it
// is an hour old. Every writer of user-visible files goes through here. Throws LoadError(path,
// ...).
void write_file_atomically(const std::string& path, std::string_view bytes);

// Renames an unreadable file the program is about to replace to `PATH.corrupt-N` (the first free
// N) so that the user's data is kept; returns the new name. Throws LoadError when it cannot.
std::string move_aside(const std::string& path);

}  // namespace gw
