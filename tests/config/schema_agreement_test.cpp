// The C++ strict reader rejects each structural mistake of schema_mutations.json at the pointer
// listed there; tests/schema/check_config_schema.py checks the JSON Schema on the same cases.

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "engine/config/config_document.hpp"

namespace storesep::config {
namespace {

using nlohmann::json;

const std::filesystem::path kSource(STORESEP_SOURCE_DIR);

json ReadJson(const std::filesystem::path& path) {
  std::ifstream in(path);
  return json::parse(in);
}

TEST(SchemaAgreement, ReaderRejectsEachMutationAtTheSamePointer) {
  const json cases = ReadJson(kSource / "tests/config/schema_mutations.json")["cases"];
  ASSERT_GE(cases.size(), 20u);
  for (const json& c : cases) {
    json document = ReadJson(kSource / "configs" / c["config"].get<std::string>());
    const json::json_pointer pointer(c["pointer"].get<std::string>());
    if (c.value("delete", false)) {
      document[pointer.parent_pointer()].erase(pointer.back());
    } else {
      document[pointer] = c["value"];
    }
    Diagnostics diagnostics;
    ParseConfiguration(document, diagnostics);
    bool found = false;
    for (const auto& d : diagnostics.Items()) found = found || d.pointer == c["expect"].get<std::string>();
    EXPECT_TRUE(found) << c.dump() << "\n  reader said: "
                       << (diagnostics.Empty() ? "nothing" : diagnostics.Format("x.json").front());
  }
}

}  // namespace
}  // namespace storesep::config
