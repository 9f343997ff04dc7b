// Plugins built wrong on purpose, one per way a plugin can be refused, plus a
// good one; compiled once per case with TEST_PLUGIN_CASE set.
#include <tether/plugin.h>

#include <cstddef>

namespace {

struct Item {
    uint32_t a;
    float k;
};

void project(tether_particles *, void *, uint32_t, const tether_step *) {}

#if TEST_PLUGIN_CASE == 4  // bad_schema: offset past the end of the record
constexpr tether_param params[] = {{"a", TETHER_PARTICLE, 0, 0, 0, 0, 0, "a particle"},
                                   {"k", TETHER_NUMBER, 64, 0, 1, 0, 10, "a number"}};
#else
constexpr tether_param params[] = {{"a", TETHER_PARTICLE, 0, 0, 0, 0, 0, "a particle"},
                                   {"k", TETHER_NUMBER, offsetof(Item, k), 0, 1, 0, 10, "a number"}};
#endif

const tether_constraint_kind kind = {
    sizeof(tether_constraint_kind), TEST_PLUGIN_KIND, "a test kind", sizeof(Item), params, 2, nullptr, project,
    nullptr, nullptr, nullptr};

int register_kinds(const tether_registry *r) {
    if (r->constraint(r->host, &kind)) return 1;
#if TEST_PLUGIN_CASE == 3  // twice: the same kind registered again
    if (r->constraint(r->host, &kind)) return 1;
#endif
    return 0;
}

}  // namespace

#if TEST_PLUGIN_CASE == 1  // wrong_abi
extern "C" TETHER_EXPORT uint32_t tether_plugin_abi_version(void) { return TETHER_ABI_VERSION + 41; }
extern "C" TETHER_EXPORT int tether_plugin_register(const tether_registry *r) { return register_kinds(r); }
#elif TEST_PLUGIN_CASE == 2  // no_entry: a library, but not a plugin
extern "C" TETHER_EXPORT int something_else(void) { return register_kinds(nullptr); }
#else
TETHER_PLUGIN(register_kinds)
#endif
