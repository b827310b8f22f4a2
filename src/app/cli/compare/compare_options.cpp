#include "app/cli/compare/compare_options.h"

#include <memory>

namespace phonglab::cli {

Command add_compare_command(CLI::App& top) {
    struct Parsed {
        CompareOptions options;
        std::string level;
    };
    auto parsed = std::make_shared<Parsed>();
    CompareOptions& compare = parsed->options;
    CLI::App* compare_cli = top.add_subcommand("compare", "check two renders of one scene against each other");
    compare_cli->add_option("A", compare.a, "first PNG (e.g. the GPU render)")->required();
    compare_cli->add_option("B", compare.b, "second PNG (e.g. the reference render)")->required();
    compare_cli->add_option("--heatmap", compare.heatmap, "write a PNG of the differences")
        ->default_str("none");
    compare_cli
        ->add_option("--ties", compare.ties,
                     "B's depth ties decided the other way (the .ties.png render --backend reference wrote)")
        ->default_str("none");
    compare_cli->add_option("--level", parsed->level, "the match's level: exact or conformant")
        ->check(CLI::IsMember({"exact", "conformant"}))
        ->default_str("from the images: exact for llvmpipe's, else conformant");
    return {compare_cli, [parsed] {
                CompareOptions options = parsed->options;
                if (!parsed->level.empty()) options.level = parse_level(parsed->level);
                return compare_command(options);
            }};
}

}  // namespace phonglab::cli
