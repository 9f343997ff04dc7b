#pragma once
// Finds plugins and opens them on demand. Each plugin directory holds
// NAME.so beside a manifest NAME.kinds (one kind per line), so looking a kind
// up reads text files only: a library is opened when a scene first names one
// of its kinds, and checked then (ABI version, entry points, kinds and schemas
// against its manifest). A refused library stays refused, with its reason.
// A kind two plugins of the same directory list is refused as ambiguous.
#include <tether/plugin.h>

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace tether {

enum class KindCategory { constraint, collider, integrator };
const char *category_name(KindCategory c);

struct Kind {
    KindCategory category;
    const void *descriptor;  // tether_constraint_kind, tether_collider_kind or tether_integrator_kind
    std::string plugin;      // the plugin's name (its file stem)

    const char *name() const;
    const char *doc() const;
    uint32_t record_size() const;
    const tether_param *params() const;
    uint32_t param_count() const;
    tether_init_fn init() const;
    const tether_constraint_kind *constraint() const {
        return category == KindCategory::constraint ? static_cast<const tether_constraint_kind *>(descriptor) : nullptr;
    }
    const tether_collider_kind *collider() const {
        return category == KindCategory::collider ? static_cast<const tether_collider_kind *>(descriptor) : nullptr;
    }
    const tether_integrator_kind *integrator() const {
        return category == KindCategory::integrator ? static_cast<const tether_integrator_kind *>(descriptor) : nullptr;
    }
};

struct PluginFile {
    // Copies of the plugin's kind structs, zero-extended to this header's size,
    // so fields a plugin's older header lacks read as null.
    std::vector<std::shared_ptr<void>> descriptors;
    std::string name;
    std::filesystem::path library;
    std::vector<std::string> manifest_kinds;
    bool opened = false;
    std::string error;  // set when the library was refused
    std::vector<Kind> kinds;
};

class PluginCatalog {
public:
    // Earlier directories shadow later ones for the same kind name.
    explicit PluginCatalog(std::vector<std::filesystem::path> directories);

    // The directories of TETHER_PLUGIN_PATH, then the built-in plugins'
    // (<prefix>/lib/tether/plugins, found by layout::plugin_dir()).
    static std::vector<std::filesystem::path> default_directories();

    // Finds a kind, opening its plugin if needed; nullptr with *error set otherwise.
    const Kind *find(const std::string &kind, std::string *error);

    // Opens every plugin (for `tether plugins`).
    void open_all();

    const std::vector<std::filesystem::path> &directories() const { return directories_; }
    const std::vector<std::unique_ptr<PluginFile>> &plugins() const { return plugins_; }
    std::vector<std::string> loaded() const;  // names of plugins opened successfully

private:
    void open(PluginFile &plugin);
    std::vector<std::filesystem::path> directories_;
    std::vector<std::unique_ptr<PluginFile>> plugins_;
    std::map<std::string, PluginFile *> by_kind_;
    std::map<std::string, std::string> ambiguous_;  // kind → why it cannot be found
};

}  // namespace tether
