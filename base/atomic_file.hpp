// Writing a result file so that an interrupted or failed write never leaves
// half a file under its name, nor damages a good file that was there: the
// content goes to a temporary file beside it, flushed to the disk and renamed
// over it when complete. A path through symlinks writes the file they point
// at (the links stay); an existing file keeps its mode and owner; a file
// without write permission is refused, whoever runs featc.
#pragma once

#include <functional>
#include <iosfwd>
#include <optional>
#include <string>

namespace featc {

// Calls `write` with the path of a temporary file beside `path` (for
// writers that take a file name, such as OCCT's), then renames it over
// `path`. `write` returns the reason when it fails. On any failure the
// temporary is removed and the message is "cannot write 'PATH': reason".
std::optional<std::string> writeThroughTemporary(
    const std::string& path, const std::function<std::optional<std::string>(const std::string&)>& write);

// The same for a writer into a binary stream, set to 17 significant digits
// so that doubles written as text read back exactly.
std::optional<std::string> writeAtomically(const std::string& path,
                                           const std::function<void(std::ostream&)>& write);

}  // namespace featc
