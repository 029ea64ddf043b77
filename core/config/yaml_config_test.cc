#include "core/config/yaml_config.h"

#include <gtest/gtest.h>

namespace purkinje {
namespace {

const char* kText = R"(camera:
  focal_length_mm: 1.3
  f_number: abc
leds:
  - [1, 2, 3]
  - [4, 5]
)";

TEST(YamlConfig, ReadsTypedFields) {
  const auto root = ConfigNode::LoadString(kText, "test.yaml");
  EXPECT_DOUBLE_EQ(root["camera"].Get<double>("focal_length_mm"), 1.3);
  EXPECT_EQ(root["leds"].Size(), 2u);
  EXPECT_EQ(root["leds"].At(0).AsNumbers(3)[2], 3.0);
  EXPECT_EQ(root["camera"].GetOr<int>("missing", 7), 7);
}

TEST(YamlConfig, BadNumberNamesFieldAndLine) {
  const auto root = ConfigNode::LoadString(kText, "test.yaml");
  try {
    root["camera"].Get<double>("f_number");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("test.yaml:3:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("camera.f_number"), std::string::npos) << msg;
  }
}

TEST(YamlConfig, WrongLengthAndMissingFieldAreReported) {
  const auto root = ConfigNode::LoadString(kText, "test.yaml");
  EXPECT_THROW(root["leds"].At(1).AsNumbers(3), ConfigError);
  try {
    root["camera"]["resolution"];
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("camera.resolution"), std::string::npos);
  }
}

TEST(YamlConfig, SyntaxErrorHasLine) {
  try {
    ConfigNode::LoadString("a: [1, 2\nb: 3\n", "broken.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.yaml:"), std::string::npos);
  }
}

}  // namespace
}  // namespace purkinje
