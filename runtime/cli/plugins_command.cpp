#include "cli/commands.h"
#include "plugins/plugin_catalog.h"

#include <cmath>
#include <cstdio>
#include <iostream>

namespace tether::cli {

namespace {

const char *type_name(tether_param_type t) {
    switch (t) {
    case TETHER_NUMBER: return "number";
    case TETHER_BOOL: return "bool";
    case TETHER_PARTICLE: return "particle";
    case TETHER_VEC3: return "vec3";
    }
    return "?";
}

std::string default_text(const tether_param &p) {
    if (p.type == TETHER_PARTICLE || (p.flags & TETHER_REQUIRED)) return "required";
    if (std::isnan(p.default_value)) return "derived";
    if (p.type == TETHER_BOOL) return p.default_value != 0 ? "true" : "false";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", p.default_value);
    return buf;
}

}  // namespace

int plugins_command(const Arguments &args) {
    if (!args.empty()) {
        std::cerr << "tether plugins: takes no arguments\n";
        return 2;
    }
    PluginCatalog catalog(PluginCatalog::default_directories());
    std::printf("plugin directories:");
    for (const auto &d : catalog.directories()) std::printf(" %s", d.c_str());
    std::printf("\n");
    catalog.open_all();
    int refused = 0;
    for (const auto &plugin : catalog.plugins()) {
        std::printf("\n%s  (%s)\n", plugin->name.c_str(), plugin->library.c_str());
        if (!plugin->error.empty()) {
            std::printf("  REFUSED: %s\n", plugin->error.c_str());
            ++refused;
            continue;
        }
        for (const Kind &k : plugin->kinds) {
            std::printf("  %s %s — %s\n", category_name(k.category), k.name(), k.doc() ? k.doc() : "");
            for (uint32_t i = 0; i < k.param_count(); ++i) {
                const tether_param &p = k.params()[i];
                std::printf("    %-12s %-8s %-9s", p.name, type_name(p.type), default_text(p).c_str());
                if (p.type == TETHER_NUMBER || p.type == TETHER_VEC3) std::printf(" [%g, %g]", p.min, p.max);
                std::printf("  %s\n", p.doc);
            }
        }
    }
    return refused ? 1 : 0;
}

}  // namespace tether::cli
