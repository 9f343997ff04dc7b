#include "cli/commands.h"
#include "cli/json_writer.h"
#include "cli/options.h"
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

bool required(const tether_param &p) { return p.type == TETHER_PARTICLE || (p.flags & TETHER_REQUIRED); }
bool derived(const tether_param &p) { return !required(p) && std::isnan(p.default_value); }
bool ranged(const tether_param &p) { return p.type == TETHER_NUMBER || p.type == TETHER_VEC3; }

std::string default_text(const tether_param &p) {
    if (required(p)) return "required";
    if (derived(p)) return "derived";
    if (p.type == TETHER_BOOL) return p.default_value != 0 ? "true" : "false";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", p.default_value);
    return buf;
}

void print_text(const PluginCatalog &catalog) {
    std::printf("plugin directories:");
    for (const auto &d : catalog.directories()) std::printf(" %s", d.c_str());
    std::printf("\n");
    for (const auto &plugin : catalog.plugins()) {
        std::printf("\n%s  (%s)\n", plugin->name.c_str(), plugin->library.c_str());
        if (!plugin->error.empty()) {
            std::printf("  REFUSED: %s\n", plugin->error.c_str());
            continue;
        }
        for (const Kind &k : plugin->kinds) {
            std::printf("  %s %s — %s\n", category_name(k.category), k.name(), k.doc() ? k.doc() : "");
            for (uint32_t i = 0; i < k.param_count(); ++i) {
                const tether_param &p = k.params()[i];
                std::printf("    %-12s %-8s %-9s", p.name, type_name(p.type), default_text(p).c_str());
                if (ranged(p)) std::printf(" [%g, %g]", p.min, p.max);
                std::printf("  %s\n", p.doc);
            }
        }
    }
}

// A parameter as data: "default" is null when required or derived (the
// flags say which), a number, a bool, or [x, y, z] for a vec3.
void write_param(JsonWriter &j, const tether_param &p) {
    j.begin().key("name").value(p.name).key("type").value(type_name(p.type));
    j.key("required").value(required(p)).key("derived").value(derived(p)).key("default");
    if (required(p) || derived(p)) j.null();
    else if (p.type == TETHER_BOOL) j.value(p.default_value != 0);
    else if (p.type == TETHER_VEC3) j.begin_array().value(p.default_value).value(p.default_value).value(p.default_value).end_array();
    else j.value(p.default_value);
    j.key("min");
    ranged(p) ? j.value(p.min) : j.null();
    j.key("max");
    ranged(p) ? j.value(p.max) : j.null();
    j.key("doc").value(p.doc).end();
}

void write_kind(JsonWriter &j, const Kind &k) {
    j.begin().key("category").value(category_name(k.category)).key("name").value(k.name());
    j.key("doc").value(k.doc() ? k.doc() : "").key("record_size").value(k.record_size());
    j.key("params").begin_array();
    for (uint32_t i = 0; i < k.param_count(); ++i) write_param(j, k.params()[i]);
    j.end_array().key("counters").begin_array();
    if (const tether_constraint_kind *c = k.constraint(); c && c->counter_names)
        for (const char *const *name = c->counter_names; *name; ++name) j.value(*name);
    j.end_array().end();
}

void print_json(const PluginCatalog &catalog) {
    JsonWriter j;
    j.begin().key("directories").begin_array();
    for (const auto &d : catalog.directories()) j.value(d.string());
    j.end_array().key("plugins").begin_array();
    for (const auto &plugin : catalog.plugins()) {
        j.begin().key("name").value(plugin->name).key("library").value(plugin->library.string());
        j.key("manifest").begin_array();
        for (const std::string &kind : plugin->manifest_kinds) j.value(kind);
        j.end_array().key("refused");
        plugin->error.empty() ? j.null() : j.value(plugin->error);
        j.key("kinds").begin_array();
        for (const Kind &k : plugin->kinds) write_kind(j, k);
        j.end_array().end();
    }
    j.end_array().end();
    std::cout << j.str() << "\n";
}

}  // namespace

int plugins_command(const Arguments &args) {
    bool json = false;
    const std::vector<Option> options = {
        {"--json", nullptr, "print the plugins and their kinds' schemas as one JSON object",
         [&](const std::string &, std::string *) { return json = true; }},
    };
    std::vector<std::string> positional;
    std::string error;
    if (parse_options(args, options, &positional, &error) && !positional.empty())
        error = "takes no arguments, got " + positional[0];
    if (!error.empty()) {
        std::cerr << "tether plugins: " << error << "\n";
        return 2;
    }
    PluginCatalog catalog(PluginCatalog::default_directories());
    catalog.open_all();
    json ? print_json(catalog) : print_text(catalog);
    for (const auto &plugin : catalog.plugins())
        if (!plugin->error.empty()) return 1;
    return 0;
}

}  // namespace tether::cli
