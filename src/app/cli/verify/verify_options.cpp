#include "app/cli/verify/verify_options.h"

#include <memory>

namespace phonglab::cli {

Command add_verify_command(CLI::App& top) {
    struct Parsed {
        VerifyOptions options;
        std::string level;
    };
    auto parsed = std::make_shared<Parsed>();
    VerifyOptions& verify = parsed->options;
    CLI::App* verify_cli = top.add_subcommand(
        "verify", "the seeded sweep: GPU vs reference and auto N vs exact over random scenes and views");
    verify_cli->add_option("--count", verify.count, "views to try")->check(CLI::Range(1, 1000000));
    verify_cli->add_option("--seed", verify.seed, "the sweep's seed");
    verify_cli->add_option("--max-side", verify.max_side, "largest width or height")
        ->check(CLI::Range(64, 4096));
    verify_cli->add_option("--out", verify.out_dir, "folder for the failing cases' scene files")
        ->default_str("none: the table only");
    verify_cli->add_option("--level", parsed->level, "the match's level: exact or conformant")
        ->check(CLI::IsMember({"exact", "conformant"}))
        ->default_str("exact on llvmpipe, else conformant");
    return {verify_cli, [parsed] {
                VerifyOptions options = parsed->options;
                if (!parsed->level.empty()) options.level = parse_level(parsed->level);
                return verify_command(options);
            }};
}

}  // namespace phonglab::cli
