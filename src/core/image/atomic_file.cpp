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
    throw FileError(path.string() + ": cannot " + what + ": " + std::strerror(error), error);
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

bool resource_ran_out(int error) {
    return error == ENOSPC || error == EDQUOT || error == EFBIG || error == ENOMEM || error == EMFILE ||
           error == ENFILE;
}

void write_file_atomically(const std::filesystem::path& path, std::string_view bytes) {
    std::string temp = write_temporary_file(path, bytes);
    if (std::rename(temp.c_str(), path.c_str()) != 0) {
        int error = errno;
        ::unlink(temp.c_str());
        fail(path, "replace", error);
    }
    sync_directory_of(path);
}

std::string write_temporary_file(const std::filesystem::path& path, std::string_view bytes) {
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
    return temp;
}

void AtomicFileSet::stage(const std::filesystem::path& path, std::string_view bytes) {
    staged_.push_back({path, write_temporary_file(path, bytes), {}});
}

void AtomicFileSet::remove_on_commit(const std::filesystem::path& path) {
    removals_.push_back(path);
}

std::vector<std::filesystem::path> AtomicFileSet::commit() {
    for (std::size_t i = 0; i < staged_.size(); ++i) put_in_place(i);
    std::vector<std::filesystem::path> removed = remove_stale();
    for (Staged& file : staged_) {
        if (!file.backup.empty()) ::unlink(file.backup.c_str());
        sync_directory_of(file.path);
    }
    staged_.clear();
    return removed;
}

// The i-th file renamed over its old one, that one kept aside first; where either fails, every
// file back as it was.
void AtomicFileSet::put_in_place(std::size_t i) {
    Staged& file = staged_[i];
    try {
        file.backup = keep_aside(file.path);
    } catch (const FileError&) {
        roll_back(i);
        throw;
    }
    if (std::rename(file.temp.c_str(), file.path.c_str()) != 0) {
        int error = errno;
        const std::filesystem::path failed = file.path;  // roll_back() empties the set
        roll_back(i);
        fail(failed, "replace", error);
    }
    file.temp.clear();
}

// A file, never a directory of that name; one that cannot go stays, as a lone save leaves it.
std::vector<std::filesystem::path> AtomicFileSet::remove_stale() const {
    std::vector<std::filesystem::path> removed;
    for (const std::filesystem::path& path : removals_) {
        struct stat stale {};
        if (::lstat(path.c_str(), &stale) == 0 && !S_ISDIR(stale.st_mode) && ::unlink(path.c_str()) == 0)
            removed.push_back(path);
    }
    return removed;
}

AtomicFileSet::~AtomicFileSet() {
    for (const Staged& file : staged_)
        if (!file.temp.empty()) ::unlink(file.temp.c_str());
}

// A hard link to the file at `path` under a new name beside it (a copy where the file system has no
// links), so that a failed commit can put it back; empty where there is no regular file there.
std::string AtomicFileSet::keep_aside(const std::filesystem::path& path) {
    struct stat old {};
    if (::lstat(path.c_str(), &old) != 0 || !S_ISREG(old.st_mode)) return {};
    std::string backup = path.string() + ".XXXXXX";
    int fd = ::mkstemp(backup.data());
    if (fd < 0) fail(path, "keep the old file aside", errno);
    ::close(fd);
    ::unlink(backup.c_str());
    if (::link(path.c_str(), backup.c_str()) == 0) return backup;
    std::error_code error;
    if (std::filesystem::copy_file(path, backup, error)) return backup;
    ::unlink(backup.c_str());
    fail(path, "keep the old file aside", error.value());
}

// Each file before the `failed` one back as it was: the old one renamed back, or the new one
// removed where there was none; the temporary files left removed.
void AtomicFileSet::roll_back(std::size_t failed) {
    for (std::size_t j = failed; j-- > 0;) {
        const Staged& file = staged_[j];
        if (!file.backup.empty()) std::rename(file.backup.c_str(), file.path.c_str());
        else ::unlink(file.path.c_str());
    }
    if (!staged_[failed].backup.empty()) ::unlink(staged_[failed].backup.c_str());
    for (std::size_t k = failed; k < staged_.size(); ++k) ::unlink(staged_[k].temp.c_str());
    staged_.clear();
}

}  // namespace phonglab
