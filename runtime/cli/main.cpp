// tether: runs Lua scenes, scene tests, and lists plugins.
#include "cli/commands.h"

#include <cstdio>
#include <cstring>

static const char *usage =
    "usage: tether <command> [options]\n"
    "\n"
    "  run SCENE.lua [--steps N] [--set key=value]... [--json]\n"
    "                [--record FILE.csv|FILE.jsonl [--record-particles 1,5,9] [--record-every N]]\n"
    "                [--snapshot FILE.png] [--film FILE.png [--every K]] [--size WxH] [--timing]\n"
    "        build the scene's world and step it N times (default 600); --record writes\n"
    "        energies, stretch and chosen particles' positions per step; pictures of it\n"
    "  test [PATH...] [--junit FILE.xml] [--shard I/N]\n"
    "        run scene tests (*_test.lua files, directories searched); ends with 'N passed, N failed'\n"
    "  bench [--quick] [--only NAME]... [--out DIR] [--shard I/N]\n"
    "        run the benchmark problems (scripts/bench): time against error, Pareto fronts, CSV/JSON\n"
    "  plugins [--json]\n"
    "        list the plugins found, their kinds and parameter schemas\n"
    "\n"
    "Plugins are found in the directories of TETHER_PLUGIN_PATH (':'-separated), then in\n"
    "<executable>/../lib/tether/plugins.\n";

int main(int argc, char **argv) {
    if (argc < 2 || !std::strcmp(argv[1], "help") || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
        std::fputs(usage, argc < 2 ? stderr : stdout);
        return argc < 2 ? 2 : 0;
    }
    const tether::cli::Arguments args(argv + 2, argv + argc);
    const std::string command = argv[1];
    if (command == "run") return tether::cli::run_command(args);
    if (command == "test") return tether::cli::test_command(args);
    if (command == "plugins") return tether::cli::plugins_command(args);
    if (command == "bench") return tether::cli::bench_command(args);
    std::fprintf(stderr, "tether: unknown command '%s'\n\n%s", argv[1], usage);
    return 2;
}
