// The catalog opens a plugin only when a kind of it is asked for, and refuses
// broken plugins with their path and the reason, without crashing.
#include "plugins/plugin_catalog.h"

#include <gtest/gtest.h>

#include <cstddef>

using tether::PluginCatalog;

namespace {

std::string refusal(const std::string &kind) {
    PluginCatalog catalog({TEST_PLUGIN_DIR});
    std::string error;
    EXPECT_EQ(catalog.find(kind, &error), nullptr);
    return error;
}

}  // namespace

TEST(PluginCatalog, FindsAndOpensOnlyThePluginAskedFor) {
    PluginCatalog catalog({TEST_PLUGIN_DIR});
    EXPECT_TRUE(catalog.loaded().empty());
    std::string error;
    const tether::Kind *kind = catalog.find("good_kind", &error);
    ASSERT_NE(kind, nullptr) << error;
    EXPECT_STREQ(kind->name(), "good_kind");
    EXPECT_EQ(kind->category, tether::KindCategory::constraint);
    EXPECT_EQ(catalog.loaded(), std::vector<std::string>{"good"});
}

TEST(PluginCatalog, UnknownKindNamesDirectoriesAndAvailableKinds) {
    const std::string error = refusal("no_such_kind");
    EXPECT_NE(error.find("unknown kind 'no_such_kind'"), std::string::npos) << error;
    EXPECT_NE(error.find(std::string("looked in: ") + TEST_PLUGIN_DIR), std::string::npos) << error;
    EXPECT_NE(error.find("kinds available:"), std::string::npos) << error;
    EXPECT_NE(error.find("good_kind"), std::string::npos) << error;
}

TEST(PluginCatalog, RefusesWrongAbiVersionWithPath) {
    const std::string error = refusal("wrong_abi_kind");
    EXPECT_NE(error.find("wrong_abi.so"), std::string::npos) << error;
    EXPECT_NE(error.find("ABI version " + std::to_string(TETHER_ABI_VERSION + 41)), std::string::npos) << error;
}

TEST(PluginCatalog, RefusesLibraryWithoutEntryPoint) {
    const std::string error = refusal("no_entry_kind");
    EXPECT_NE(error.find("no_entry.so"), std::string::npos) << error;
    EXPECT_NE(error.find("missing entry point tether_plugin_abi_version"), std::string::npos) << error;
}

TEST(PluginCatalog, RefusesFileThatIsNotALibrary) {
    const std::string error = refusal("not_a_library_kind");
    EXPECT_NE(error.find("not_a_library.so"), std::string::npos) << error;
    EXPECT_NE(error.find("not a loadable library"), std::string::npos) << error;
}

TEST(PluginCatalog, RefusesManifestWithoutLibrary) {
    const std::string error = refusal("missing_kind");
    EXPECT_NE(error.find("missing.so: no such file"), std::string::npos) << error;
}

TEST(PluginCatalog, RefusesKindRegisteredTwice) {
    const std::string error = refusal("twice_kind");
    EXPECT_NE(error.find("twice.so"), std::string::npos) << error;
    EXPECT_NE(error.find("twice"), std::string::npos) << error;
}

TEST(PluginCatalog, RefusesInvalidSchema) {
    const std::string error = refusal("bad_schema_kind");
    EXPECT_NE(error.find("bad_schema.so"), std::string::npos) << error;
    EXPECT_NE(error.find("parameter 1 'k': offset 64 does not fit the 8-byte record"), std::string::npos) << error;
}

// Every way a kind's schema can be unsound is refused when the plugin is
// opened, with the plugin's path and what is wrong with which parameter.
TEST(PluginCatalog, RefusesEachKindOfUnsoundSchema) {
    const std::pair<std::string, std::string> cases[] = {
        {"bad_param_name", "parameter 1 'Stiff-ness': invalid name"},
        {"param_twice", "parameter 1 'a': declared twice"},
        {"bad_range", "parameter 1 'k': min > max"},
        {"reserved_group", "parameter 1 'group': 'group' is reserved for the host"},
        {"bad_type", "parameter 1 'k': unknown type"},
        {"no_doc", "parameter 1 'k': no doc line"},
        {"old_header", "is smaller than " + std::to_string(offsetof(tether_constraint_kind, residual)) +
                           " (built against another header?)"},
        {"no_project", "constraint kind 'no_project_kind' has no project()"},
    };
    for (const auto &[plugin, why] : cases) {
        SCOPED_TRACE(plugin);
        const std::string error = refusal(plugin + "_kind");
        EXPECT_NE(error.find(plugin + ".so: "), std::string::npos) << error;
        EXPECT_NE(error.find(why), std::string::npos) << error;
    }
}

// Two plugins of one directory both listing a kind: neither is opened.
TEST(PluginCatalog, RefusesAKindTwoPluginsOfOneDirectoryList) {
    PluginCatalog catalog({TEST_PLUGIN_DIR});
    std::string error;
    EXPECT_EQ(catalog.find("twin_kind", &error), nullptr);
    EXPECT_NE(error.find(std::string("kind 'twin_kind' is listed by two plugins in ") + TEST_PLUGIN_DIR +
                         " (twin_a.kinds and twin_b.kinds)"),
              std::string::npos)
        << error;
    EXPECT_TRUE(catalog.loaded().empty());
}

TEST(PluginCatalog, RefusesKindsThatDisagreeWithManifest) {
    const std::string error = refusal("listed_kind");
    EXPECT_NE(error.find("mismatch.so"), std::string::npos) << error;
    EXPECT_NE(error.find("registers kinds { registered_kind } but its manifest"), std::string::npos) << error;
}

TEST(PluginCatalog, ARefusedPluginStaysRefusedAndOthersStillLoad) {
    PluginCatalog catalog({TEST_PLUGIN_DIR});
    std::string first, second;
    EXPECT_EQ(catalog.find("wrong_abi_kind", &first), nullptr);
    EXPECT_EQ(catalog.find("wrong_abi_kind", &second), nullptr);
    EXPECT_EQ(first, second);
    EXPECT_NE(catalog.find("good_kind", &first), nullptr);
}

TEST(PluginCatalog, EarlierDirectoriesShadowLaterOnes) {
    PluginCatalog catalog({TEST_PLUGIN_DIR, BUILTIN_PLUGIN_DIR});
    std::string error;
    const tether::Kind *stick = catalog.find("stick", &error);
    ASSERT_NE(stick, nullptr) << error;
    EXPECT_EQ(stick->plugin, "stick");
    EXPECT_EQ(catalog.loaded(), std::vector<std::string>{"stick"});
}
