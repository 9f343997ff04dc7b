// The catalog opens a plugin only when a kind of it is asked for, and refuses
// broken plugins with their path and the reason, without crashing.
#include "plugins/plugin_catalog.h"

#include <gtest/gtest.h>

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
