#include "lumis/image/atomic_write.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

#include "lumis/math/error.h"

namespace lumis {

namespace {

std::string cannot_write(const std::string& path, int err) {
    return "cannot write '" + path + "': " + std::strerror(err);
}

// Creating the temporary file up front turns "no such directory" or "permission denied" into
// one clear message, instead of whatever the image library would say about the odd tmp name.
void create_empty_file(const std::string& tmp_path, const std::string& path) {
    int fd = ::open(tmp_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
    if (fd < 0) throw Error(cannot_write(path, errno));
    ::close(fd);
}

} // namespace

void write_file_atomically(const std::string& path,
                           const std::function<void(const std::string& tmp_path)>& writer) {
    // The pid keeps two lumis processes writing the same file from clobbering each other's
    // temporary file; the last rename wins, and both results are complete files.
    const std::string tmp_path = path + ".tmp-" + std::to_string(::getpid());
    create_empty_file(tmp_path, path);
    try {
        writer(tmp_path);
    } catch (...) {
        std::remove(tmp_path.c_str());
        throw;
    }
    if (std::rename(tmp_path.c_str(), path.c_str()) != 0) {
        int err = errno;
        std::remove(tmp_path.c_str());
        throw Error(cannot_write(path, err));
    }
}

} // namespace lumis
