// plugin_fixture.h — what the plugin tests and the stick benchmark share: a
// built plugin loaded the way the host loads it, a particle SoA the caller
// owns, and item records filled through a kind's parameter schema.
//
// Free of GoogleTest so the benchmark uses the same code; misuse (an unknown
// parameter name, a library that does not open) throws std::runtime_error,
// which GoogleTest reports as a failure.
#pragma once

#include <tether/plugin.h>

#include <dlfcn.h>

#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace tether_test {

// A plugin library opened with dlopen, and the kinds its tether_plugin_register
// reported through a capturing tether_registry. The kinds point into the
// library, so they are valid while this object lives.
class Plugin {
  public:
    explicit Plugin(const char *path) : handle_(dlopen(path, RTLD_NOW | RTLD_LOCAL)) {
        if (!handle_) throw std::runtime_error(std::string("dlopen: ") + dlerror());
        const auto version = reinterpret_cast<uint32_t (*)()>(dlsym(handle_, "tether_plugin_abi_version"));
        const auto reg = reinterpret_cast<int (*)(const tether_registry *)>(dlsym(handle_, "tether_plugin_register"));
        if (!version || !reg) {
            dlclose(handle_);
            throw std::runtime_error(std::string(path) + ": missing a TETHER_PLUGIN entry point");
        }
        abi_version = version();
        if (abi_version != TETHER_ABI_VERSION) return;  // the host would not register it either
        const tether_registry registry = {TETHER_ABI_VERSION, this, add_constraint, add_collider,
                                          add_integrator};
        register_result = reg(&registry);
    }
    ~Plugin() { dlclose(handle_); }
    Plugin(const Plugin &) = delete;
    Plugin &operator=(const Plugin &) = delete;

    // "constraint stick", "collider plane", ... grouped by sort of kind; a kind
    // whose size field is not its struct's size is marked.
    std::vector<std::string> kinds() const {
        std::vector<std::string> names;
        auto add = [&](const char *what, const auto &list) {
            for (const auto *k : list)
                names.push_back(std::string(what) + " " + k->name +
                                (k->size == sizeof *k ? "" : " (wrong size field)"));
        };
        add("constraint", constraints);
        add("collider", colliders);
        add("integrator", integrators);
        return names;
    }

    uint32_t abi_version = 0;
    int register_result = -1;
    std::vector<const tether_constraint_kind *> constraints;
    std::vector<const tether_collider_kind *> colliders;
    std::vector<const tether_integrator_kind *> integrators;

  private:
    static int add_constraint(void *host, const tether_constraint_kind *k) {
        static_cast<Plugin *>(host)->constraints.push_back(k);
        return 0;
    }
    static int add_collider(void *host, const tether_collider_kind *k) {
        static_cast<Plugin *>(host)->colliders.push_back(k);
        return 0;
    }
    static int add_integrator(void *host, const tether_integrator_kind *k) {
        static_cast<Plugin *>(host)->integrators.push_back(k);
        return 0;
    }
    void *handle_;
};

// Particle storage in the host's layout. place() puts a particle at rest
// (x* = x); view() hands out the pointers, so do not resize after it.
struct Particles {
    explicit Particles(uint32_t n)
        : x(n), y(n), z(n), px(n), py(n), pz(n), ax(n), ay(n), az(n), inv_mass(n, 1.0f) {}

    void place(uint32_t i, std::array<float, 3> at, float w = 1.0f) {
        x[i] = px[i] = at[0];
        y[i] = py[i] = at[1];
        z[i] = pz[i] = at[2];
        inv_mass[i] = w;
    }
    std::array<float, 3> pos(uint32_t i) const { return {x[i], y[i], z[i]}; }
    uint32_t count() const { return uint32_t(x.size()); }
    tether_particles view() {
        return {count(),   x.data(),  y.data(),  z.data(),  px.data(),      py.data(),
                pz.data(), ax.data(), ay.data(), az.data(), inv_mass.data()};
    }

    std::vector<float> x, y, z, px, py, pz, ax, ay, az, inv_mass;
};

inline float distance(const Particles &p, uint32_t a, uint32_t b) {
    return std::hypot(p.x[b] - p.x[a], p.y[b] - p.y[a], p.z[b] - p.z[a]);
}

inline const tether_param *find_param(const tether_param *params, uint32_t count, const char *name) {
    for (uint32_t k = 0; k < count; ++k)
        if (params[k].name && std::strcmp(params[k].name, name) == 0) return &params[k];
    return nullptr;
}

// Item records, contiguous as the host stores them, filled the way the host
// fills them from a scene: every parameter from its schema default (NaN for
// TETHER_DERIVED), then the given ones by name, then the kind's init().
class Items {
  public:
    Items(const tether_param *params, uint32_t param_count, uint32_t item_size, uint32_t count)
        : params_(params), param_count_(param_count), item_size_(item_size), bytes_(size_t(item_size) * count) {
        for (uint32_t i = 0; i < count; ++i)
            for (uint32_t k = 0; k < param_count; ++k) fill_default(i, params[k]);
    }
    explicit Items(const tether_constraint_kind &k, uint32_t count = 1)
        : Items(k.params, k.param_count, k.item_size, count) {}
    explicit Items(const tether_collider_kind &k, uint32_t count = 1)
        : Items(k.params, k.param_count, k.item_size, count) {}
    explicit Items(const tether_integrator_kind &k) : Items(k.params, k.param_count, k.settings_size, 1) {}

    // NUMBER, BOOL or PARTICLE.
    Items &set(const char *name, double value, uint32_t item = 0) {
        const tether_param &p = param(name);
        if (p.type == TETHER_NUMBER) write(item, p.offset, float(value));
        else if (p.type == TETHER_VEC3) throw std::runtime_error(std::string(name) + " is a VEC3");
        else write(item, p.offset, uint32_t(value));
        return *this;
    }
    Items &set(const char *name, std::array<float, 3> value, uint32_t item = 0) {
        const tether_param &p = param(name);
        if (p.type != TETHER_VEC3) throw std::runtime_error(std::string(name) + " is not a VEC3");
        write(item, p.offset, value);
        return *this;
    }
    double number(const char *name, uint32_t item = 0) const {
        const tether_param &p = param(name);
        if (p.type == TETHER_NUMBER) return read<float>(item, p.offset);
        if (p.type == TETHER_VEC3) throw std::runtime_error(std::string(name) + " is a VEC3");
        return read<uint32_t>(item, p.offset);
    }
    std::array<float, 3> vec3(const char *name, uint32_t item = 0) const {
        const tether_param &p = param(name);
        if (p.type != TETHER_VEC3) throw std::runtime_error(std::string(name) + " is not a VEC3");
        return read<std::array<float, 3>>(item, p.offset);
    }

    // Runs init on every record, as the host does when items are added;
    // returns the first error message, or "" when all were accepted.
    std::string init(tether_init_fn init, const tether_particles &p) {
        char err[256] = "";
        for (uint32_t i = 0; i < count(); ++i)
            if (init && init(&p, record(i), err, sizeof err) != 0)
                return err[0] ? err : "init failed without a message";
        return "";
    }

    void *data() { return bytes_.data(); }
    uint32_t count() const { return uint32_t(bytes_.size() / item_size_); }

  private:
    const tether_param &param(const char *name) const {
        if (const tether_param *p = find_param(params_, param_count_, name)) return *p;
        throw std::runtime_error(std::string("no parameter named ") + name);
    }
    void fill_default(uint32_t item, const tether_param &p) {
        const double d = p.default_value;
        if (p.type == TETHER_NUMBER) write(item, p.offset, float(d));
        else if (p.type == TETHER_VEC3) write(item, p.offset, std::array<float, 3>{float(d), float(d), float(d)});
        else write(item, p.offset, std::isnan(d) ? 0u : uint32_t(d));
    }
    unsigned char *record(uint32_t item) { return bytes_.data() + size_t(item) * item_size_; }
    template <class T> void write(uint32_t item, uint32_t offset, T value) {
        std::memcpy(record(item) + offset, &value, sizeof value);
    }
    template <class T> T read(uint32_t item, uint32_t offset) const {
        T value;
        std::memcpy(&value, bytes_.data() + size_t(item) * item_size_ + offset, sizeof value);
        return value;
    }

    const tether_param *params_;
    uint32_t param_count_, item_size_;
    std::vector<unsigned char> bytes_;
};

// Calls a constraint's project() on all of items, in the given step and
// pass (a soft pin needs dt), or in pass 0 of an empty step.
inline void project(const tether_constraint_kind &kind, Particles &p, Items &items, const tether_step &step = {}) {
    tether_particles view = p.view();
    kind.project(&view, items.data(), items.count(), &step);
}

// The totals of a kind's counters over all of items, in counter_names order.
inline std::vector<uint64_t> counters(const tether_constraint_kind &kind, Items &items) {
    std::vector<uint64_t> totals;
    for (const char *const *name = kind.counter_names; name && *name; ++name) totals.push_back(0);
    if (kind.counters) kind.counters(items.data(), items.count(), totals.data());
    return totals;
}

// Calls a collider's project() on all of items, in pass 0; these colliders keep no state.
inline void project(const tether_collider_kind &kind, Particles &p, Items &items) {
    tether_particles view = p.view();
    const tether_step step{};
    kind.project(&view, items.data(), items.count(), nullptr, &step);
}

// What a kind's draw() drew, captured through a tether_draw.
struct Drawing {
    struct Line {
        std::array<float, 3> a, b;
        uint32_t rgba;
    };
    struct Triangle {
        std::array<float, 3> a, b, c;
        uint32_t rgba;
    };
    std::vector<Line> lines;
    std::vector<Triangle> triangles;

    tether_draw sink() {
        return {this,
                [](void *h, const float a[3], const float b[3], uint32_t rgba) {
                    static_cast<Drawing *>(h)->lines.push_back({{a[0], a[1], a[2]}, {b[0], b[1], b[2]}, rgba});
                },
                [](void *h, const float a[3], const float b[3], const float c[3], uint32_t rgba) {
                    static_cast<Drawing *>(h)->triangles.push_back(
                        {{a[0], a[1], a[2]}, {b[0], b[1], b[2]}, {c[0], c[1], c[2]}, rgba});
                }};
    }
};

inline Drawing draw(const tether_constraint_kind &kind, Particles &p, Items &items) {
    Drawing d;
    const tether_particles view = p.view();
    const tether_draw out = d.sink();
    kind.draw(&view, items.data(), items.count(), &out);
    return d;
}

inline Drawing draw(const tether_collider_kind &kind, Particles &p, Items &items) {
    Drawing d;
    const tether_particles view = p.view();
    const tether_draw out = d.sink();
    kind.draw(&view, items.data(), items.count(), nullptr, &out);
    return d;
}

// The red, green and blue bytes of a TETHER_RGBA colour.
inline std::array<int, 3> rgb(uint32_t rgba) { return {int(rgba & 255), int(rgba >> 8 & 255), int(rgba >> 16 & 255)}; }

// What is wrong with a schema, one line per problem; empty when it is sound.
inline std::vector<std::string> schema_problems(const tether_param *params, uint32_t count,
                                                uint32_t item_size) {
    std::vector<std::string> problems;
    std::vector<bool> used(item_size, false);
    for (uint32_t k = 0; k < count; ++k) {
        const tether_param &p = params[k];
        const std::string who = p.name ? p.name : "param " + std::to_string(k);
        if (!p.name || !*p.name) problems.push_back(who + ": no name");
        if (!p.doc || !*p.doc) problems.push_back(who + ": no doc");
        const uint32_t size = p.type == TETHER_VEC3 ? 12 : 4;
        if (p.type < TETHER_NUMBER || p.type > TETHER_VEC3) problems.push_back(who + ": unknown type");
        if (p.offset % 4 != 0) problems.push_back(who + ": offset not 4-byte aligned");
        if (uint64_t(p.offset) + size > item_size) {
            problems.push_back(who + ": field ends past item_size");
            continue;
        }
        bool overlaps = false;
        for (uint32_t b = p.offset; b < p.offset + size; ++b) {
            overlaps = overlaps || used[b];
            used[b] = true;
        }
        if (overlaps) problems.push_back(who + ": overlaps another parameter");
        const bool ranged = p.type == TETHER_NUMBER || p.type == TETHER_VEC3 || p.type == TETHER_BOOL;
        if (ranged && !(p.min <= p.max)) problems.push_back(who + ": min > max");
        if (ranged && !std::isnan(p.default_value) && !(p.flags & TETHER_REQUIRED) &&
            (p.default_value < p.min || p.default_value > p.max))
            problems.push_back(who + ": default outside [min, max]");
        for (uint32_t j = 0; j < k; ++j)
            if (p.name && params[j].name && std::strcmp(p.name, params[j].name) == 0)
                problems.push_back(who + ": name used twice");
    }
    return problems;
}

inline std::string joined(const std::vector<std::string> &lines) {
    std::string s;
    for (const std::string &line : lines) s += line + "\n";
    return s;
}

}  // namespace tether_test
