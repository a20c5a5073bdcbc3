// The YAML layer refuses what yaml-cpp lets through: duplicate keys (lookups
// would silently see the first) and non-finite numbers.
#include <gtest/gtest.h>

#include <fvp/core/atomic_write.hpp>
#include <fvp/core/yaml.hpp>

namespace fvp {
namespace {

std::filesystem::path yamlFile(const std::string& name, const std::string& text) {
  const auto file = std::filesystem::temp_directory_path() / ("fvp_yaml_test_" + name + ".yaml");
  writeTextAtomic(file, text);
  return file;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(LoadYamlFile, RefusesDuplicateKeysAtAnyDepth) {
  const auto top = yamlFile("dup_top", "a: 1\nb: 2\na: 3\n");
  EXPECT_EQ(errorOf([&] { loadYamlFile(top); }), top.string() + ": duplicate key 'a' (line 3)");
  const auto deep = yamlFile("dup_deep", "list:\n  - {x: 1, y: 2, x: 3}\n");
  EXPECT_NE(errorOf([&] { loadYamlFile(deep); }).find("duplicate key 'x'"), std::string::npos);
  EXPECT_EQ(errorOf([&] { loadYamlFile(yamlFile("ok", "a: {x: 1}\nb: {x: 2}\n")); }), "");
}

TEST(Required, RefusesNonFiniteNumbersAndChecksRanges) {
  const auto file = yamlFile("numbers", "nan: .nan\ninf: -.inf\nbig: 1e999\nr: 2\n");
  const YAML::Node root = loadYamlFile(file);
  for (const char* key : {"nan", "inf", "big"})
    EXPECT_THROW(required<double>(root, key, file), Error) << key;
  EXPECT_EQ(requiredIn(root, "r", Range::closed(0, 2), file), 2);
  EXPECT_EQ(errorOf([&] { requiredIn(root, "r", Range::unitPositive(), file); }),
            file.string() + ": key 'r' must be in (0, 1], not 2");
  EXPECT_EQ(optionalIn(root, "absent", 0.5, Range::unitPositive(), file), 0.5);
}

}  // namespace
}  // namespace fvp
