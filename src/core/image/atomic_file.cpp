// Temporary file, fsync, rename, fsync of the directory: the POSIX way to replace a file all at once.
#include "phonglab/core/image/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace phonglab {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const char* what, int error) {
    throw std::runtime_error(path.string() + ": cannot " + what + ": " + std::strerror(error));
}

// A replaced file keeps its permissions (a private 0600 file stays private); a new one gets 0644.
mode_t mode_for(const std::filesystem::path& path) {
    struct stat old {};
    if (::stat(path.c_str(), &old) == 0 && S_ISREG(old.st_mode)) return old.st_mode & 07777;
    return 0644;
}

// The rename is durable once the directory entry is on disk too. Best effort: the file is already
// replaced, and some file systems refuse fsync on a directory (EINVAL), which loses nothing here.
void sync_directory_of(const std::filesystem::path& path) {
    std::filesystem::path directory = path.parent_path().empty() ? "." : path.parent_path();
    int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path, std::string_view bytes) {
    // The temporary file sits beside the target so that rename() stays on one file system.
    std::string temp = path.string() + ".XXXXXX";
    int fd = ::mkstemp(temp.data());
    if (fd < 0) fail(path, "create a temporary file beside it", errno);

    auto abandon = [&](const char* what) {
        int error = errno;
        ::close(fd);
        ::unlink(temp.c_str());
        fail(path, what, error);
    };
    for (std::size_t done = 0; done < bytes.size();) {
        ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            abandon("write");
        }
        done += static_cast<std::size_t>(n);
    }
    if (::fchmod(fd, mode_for(path)) != 0) abandon("set permissions");  // mkstemp makes 0600
    if (::fsync(fd) != 0) abandon("flush");
    if (::close(fd) != 0) {
        int error = errno;
        ::unlink(temp.c_str());
        fail(path, "close", error);
    }
    if (std::rename(temp.c_str(), path.c_str()) != 0) {
        int error = errno;
        ::unlink(temp.c_str());
        fail(path, "replace", error);
    }
    sync_directory_of(path);
}

}  // namespace phonglab
