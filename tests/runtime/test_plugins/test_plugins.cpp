// Plugins built wrong on purpose, one per way a plugin can be refused, plus a
// good one; compiled once per case with TEST_PLUGIN_CASE set (the cases are
// named in tests/runtime/CMakeLists.txt).
#include <tether/plugin.h>

#include <cstddef>

namespace {

struct Item {
    uint32_t a;
    float k;
};

[[maybe_unused]] void project(tether_particles *, void *, uint32_t, const tether_step *) {}

// The second parameter, k, is where most schema cases go wrong.
constexpr uint32_t k_offset = offsetof(Item, k);
#if TEST_PLUGIN_CASE == 4  // bad_schema: offset past the end of the record
constexpr tether_param k_param = {"k", TETHER_NUMBER, 64, 0, 1, 0, 10, "a number"};
#elif TEST_PLUGIN_CASE == 5  // bad_param_name: not lower-case letters, digits and '_'
constexpr tether_param k_param = {"Stiff-ness", TETHER_NUMBER, k_offset, 0, 1, 0, 10, "a number"};
#elif TEST_PLUGIN_CASE == 6  // param_twice: two parameters of one name
constexpr tether_param k_param = {"a", TETHER_NUMBER, k_offset, 0, 1, 0, 10, "a number"};
#elif TEST_PLUGIN_CASE == 7  // bad_range: min above max
constexpr tether_param k_param = {"k", TETHER_NUMBER, k_offset, 0, 1, 10, 0, "a number"};
#elif TEST_PLUGIN_CASE == 8  // reserved_group: 'group' is the host's key
constexpr tether_param k_param = {"group", TETHER_NUMBER, k_offset, 0, 1, 0, 10, "a number"};
#elif TEST_PLUGIN_CASE == 9  // bad_type: no such parameter type
constexpr tether_param k_param = {"k", tether_param_type(42), k_offset, 0, 1, 0, 10, "a number"};
#elif TEST_PLUGIN_CASE == 10  // no_doc: every parameter has a doc line
constexpr tether_param k_param = {"k", TETHER_NUMBER, k_offset, 0, 1, 0, 10, nullptr};
#else
constexpr tether_param k_param = {"k", TETHER_NUMBER, k_offset, 0, 1, 0, 10, "a number"};
#endif
constexpr tether_param params[] = {{"a", TETHER_PARTICLE, 0, 0, 0, 0, 0, "a particle"}, k_param};

#if TEST_PLUGIN_CASE == 11  // old_header: a size field smaller than the fields the host reads
constexpr uint32_t kind_size = offsetof(tether_constraint_kind, project);
#else
constexpr uint32_t kind_size = sizeof(tether_constraint_kind);
#endif
#if TEST_PLUGIN_CASE == 12  // no_project: a constraint that cannot project
constexpr auto project_fn = nullptr;
#else
constexpr auto project_fn = project;
#endif

const tether_constraint_kind kind = {
    kind_size, TEST_PLUGIN_KIND, "a test kind", sizeof(Item), params, 2, nullptr, project_fn, nullptr, nullptr, nullptr};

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
