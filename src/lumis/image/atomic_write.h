// Atomic file output: a render that crashes or a disk that fills up half way must never leave a
// truncated image under the final name (a later `lumis compare` would read garbage). So every
// writer writes to a temporary file in the same directory and renames it onto the target at the
// end; rename() within one file system replaces the target in a single step.
#pragma once

#include <functional>
#include <string>

namespace lumis {

// Calls `writer(tmp_path)`, which must write the whole file to tmp_path, then renames tmp_path
// onto `path`. tmp_path is `path + ".tmp-<pid>"`, in the same directory as `path`.
// If the directory does not exist or is not writable, throws lumis::Error("cannot write
// '<path>': <reason>") before calling the writer. If the writer throws, the temporary file is
// removed, `path` is left as it was, and the exception propagates unchanged.
void write_file_atomically(const std::string& path,
                           const std::function<void(const std::string& tmp_path)>& writer);

} // namespace lumis
