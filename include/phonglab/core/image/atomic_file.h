// Writing a file so that a crash or a failure leaves either the old file or the new one, never a torn one.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace phonglab {

// A file that could not be written, with the errno that said why.
struct FileError : std::runtime_error {
    FileError(const std::string& what, int error) : std::runtime_error(what), error(error) {}
    int error;
};

// Whether that errno is a resource that ran out (space, a quota, the file size limit, memory, file
// descriptors) rather than a path that cannot be written: exit status 1, not 2 (exit_status.h).
bool resource_ran_out(int error);

// Writes `bytes` to a temporary file beside `path`, flushes it, and renames it over `path`.
// Throws FileError naming the path and the reason; the old file and the directory are then as they
// were (the temporary file is removed).
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

// The first half of it: `bytes` in a new temporary file beside `path`, flushed; its name.
std::string write_temporary_file(const std::filesystem::path& path, std::string_view bytes);

// Files that replace their old ones all together or not at all: stage() writes each to a temporary
// file beside it (a failure there leaves every old file as it was), commit() renames them in the
// order staged, and where one rename fails puts back what the earlier ones replaced (each old file
// kept aside under a temporary name until the set is in) and throws FileError naming that file.
// Then it removes the files (never a directory) given to remove_on_commit and returns those it
// removed. A set destroyed uncommitted removes its temporary files.
class AtomicFileSet {
public:
    AtomicFileSet() = default;
    AtomicFileSet(const AtomicFileSet&) = delete;
    AtomicFileSet& operator=(const AtomicFileSet&) = delete;
    ~AtomicFileSet();

    void stage(const std::filesystem::path& path, std::string_view bytes);
    void remove_on_commit(const std::filesystem::path& path);  // a stale file that goes with the set
    std::vector<std::filesystem::path> commit();

private:
    struct Staged {
        std::filesystem::path path;
        std::string temp, backup;  // temp: empty once renamed; backup: empty where there was no old file
    };
    static std::string keep_aside(const std::filesystem::path& path);
    void put_in_place(std::size_t i);
    std::vector<std::filesystem::path> remove_stale() const;
    void roll_back(std::size_t failed);

    std::vector<Staged> staged_;
    std::vector<std::filesystem::path> removals_;
};

}  // namespace phonglab
