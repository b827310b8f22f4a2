// The compare fuzzer's corpus replayed in the ordinary suite: every seed keeps the fuzzer's property
// (tests/fuzz/compare-corpus: valid images and ties files of each kind, from render, and each broken
// the ways a user's file can be: cut short, a huge size, a forged or broken text chunk, records that
// do not hold), and the refusals a user meets, spelled out.
#include <filesystem>
#include <string>

#include "catch_compat.h"

#include "phonglab/core/image/image_compare_ties.h"
#include "phonglab/core/image/line_record.h"
#include "../core/test_files.h"
#include "compare_inputs.h"

using namespace phonglab;

namespace {

const std::filesystem::path kCorpusDir = PHONGLAB_COMPARE_CORPUS_DIR;

std::string refusal(const std::string& file, const std::function<void(const std::string&)>& read) {
    std::string path = (kCorpusDir / file).string();
    try {
        read(path);
    } catch (const std::exception& error) {
        std::string message = error.what();
        return message.starts_with(path) ? message.substr(path.size()) : "not naming the file: " + message;
    }
    return "read";
}

}  // namespace

TEST_CASE("every file of the compare fuzz corpus keeps the fuzzer's property", "[fuzz]") {
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(kCorpusDir)) {
        INFO(entry.path());
        CHECK(fuzz::compare_inputs_problem(test::read_bytes(entry.path())) == "");
        ++files;
    }
    CHECK(files >= 20);
}

TEST_CASE("compare's readers: the refusals of the corpus's broken files", "[fuzz]") {
    auto ties = [](const std::string& path) { load_ties_png(path); };
    auto lines = [](const std::string& path) { find_line_records(test::read_bytes(path), path); };
    auto image = [](const std::string& path) { load_png(path); };
    CHECK(refusal("valid-conformant-ties-with-lines.png", ties) == "read");
    CHECK(refusal("valid-conformant-ties-with-lines.png", lines) == "read");
    CHECK(refusal("huge-dimensions.png", image).starts_with(": cannot read as PNG"));
    // A chunk claiming 1.5 GB with 4 bytes left: refused before stb_image allocates for it.
    const std::string overlong =
        ": cannot read as PNG: truncated: the chunk at byte 5499 claims 1581193487 bytes, and 8 are left";
    CHECK(refusal("finding-overlong-idat-chunk.png", image) == overlong);
    auto decoded = [](const std::string& path) { decode_png(test::read_bytes(path), path); };
    CHECK(refusal("finding-overlong-idat-chunk.png", decoded) == overlong);
    CHECK(refusal("truncated-conformant.png", lines) == ": a PNG chunk runs past the end of the file");
    CHECK(refusal("ties-record-control-characters.png", ties) ==
          ": its ties record \"of=40x40\\x1b[2J fnv1a64=1 marked=1\" is not of=WxH fnv1a64=HEX marked=N");
    CHECK(refusal("lines-promise-more.png", lines).starts_with(": its line record promises 9"));
    CHECK(refusal("lines-outside-image.png", lines) == ": line record 1: its fragments run outside the image");
    CHECK(refusal("lines-header-garbage.png", lines).starts_with(": its line record's header is not"));
}
