// AtomicFileSet: several files replace their old ones together, and a failure at any of them leaves
// every one as it was.
#include <filesystem>
#include <string>

#include "catch_compat.h"

#include "phonglab/core/image/atomic_file.h"
#include "test_files.h"

using phonglab::AtomicFileSet;
using phonglab::FileError;
using phonglab::test::read_bytes;
using phonglab::test::TempDir;
using phonglab::test::write_bytes;

namespace {

std::size_t entries_in(const std::filesystem::path& dir) {
    return static_cast<std::size_t>(std::distance(std::filesystem::directory_iterator(dir), {}));
}

}  // namespace

TEST_CASE("an AtomicFileSet replaces every file, removes the stale one, and leaves no temporary file", "[atomic]") {
    TempDir dir;
    write_bytes(dir / "a.png", "old a");
    write_bytes(dir / "stale.png", "stale");
    {
        AtomicFileSet files;
        files.stage(dir / "a.png", "new a");
        files.stage(dir / "b.png", "new b");
        files.remove_on_commit(dir / "stale.png");
        files.remove_on_commit(dir / "never-there.png");
        CHECK(read_bytes(dir / "a.png") == "old a");  // nothing replaced before the commit
        CHECK(files.commit() == std::vector<std::filesystem::path>{dir / "stale.png"});
    }
    CHECK(read_bytes(dir / "a.png") == "new a");
    CHECK(read_bytes(dir / "b.png") == "new b");
    CHECK_FALSE(std::filesystem::exists(dir / "stale.png"));
    CHECK(entries_in(dir.path()) == 2);
}

TEST_CASE("an AtomicFileSet whose second or third rename fails leaves every file as it was", "[atomic]") {
    for (int failing : {1, 2}) {
        CAPTURE(failing);
        TempDir dir;
        write_bytes(dir / "0.png", "old 0");  // an old file that must come back, and a new one that must go
        const std::string names[3] = {"0.png", "1.png", "2.png"};
        std::filesystem::create_directory(dir / names[failing]);  // rename() over a directory fails
        write_bytes(dir / "stale.png", "stale");
        AtomicFileSet files;
        for (const std::string& name : names) files.stage(dir / name, "new " + name);
        files.remove_on_commit(dir / "stale.png");
        CHECK_THROWS_AS(files.commit(), FileError);
        CHECK(read_bytes(dir / "0.png") == "old 0");
        CHECK(std::filesystem::is_directory(dir / names[failing]));
        if (failing == 2) CHECK_FALSE(std::filesystem::exists(dir / "1.png"));
        CHECK(read_bytes(dir / "stale.png") == "stale");
        CHECK(entries_in(dir.path()) == 3);  // 0.png, the directory, stale.png: no temporary, no backup
    }
}

TEST_CASE("an AtomicFileSet that cannot stage a file, or is never committed, changes nothing", "[atomic]") {
    TempDir dir;
    write_bytes(dir / "a.png", "old a");
    {
        AtomicFileSet files;
        files.stage(dir / "a.png", "new a");
        try {
            files.stage(dir / "missing" / "b.png", "new b");
            FAIL("staged into a directory that does not exist");
        } catch (const FileError& error) {
            CHECK(error.error == ENOENT);
            CHECK_FALSE(phonglab::resource_ran_out(error.error));
        }
    }
    CHECK(read_bytes(dir / "a.png") == "old a");
    CHECK(entries_in(dir.path()) == 1);
    CHECK(phonglab::resource_ran_out(ENOSPC));
    CHECK(phonglab::resource_ran_out(EFBIG));
}
