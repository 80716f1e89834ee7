#include "frictune/sim/config.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "frictune/friction/model_json.h"
#include "frictune/sim/simulation.h"
#include "test_support.h"

namespace frictune {
namespace {

// Runs `change` on a default configuration and returns the message that it or Simulate
// throws.
template <typename Change>
std::string Rejection(Change change) {
  SimulationConfig config;
  config.scenario.duration = 0.01;
  try {
    change(config);
    Simulate(config);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "accepted";
}

TEST(Config, TheDataFileHoldsExactlyTheBuiltInDefaults) {
  SimulationConfig from_file;
  const std::string path = testing::SourcePath("data/picking_manipulator.json");
  ApplyConfigJson(ReadJsonFile(path), path, &from_file);
  EXPECT_EQ(ConfigToJson(from_file), ConfigToJson(SimulationConfig{}));
  // ... and documents every key.
  const nlohmann::json file = ReadJsonFile(path);
  const nlohmann::json defaults = ConfigToJson(SimulationConfig{});
  for (const auto& [section, keys] : defaults.items()) {
    for (const auto& [key, value] : keys.items()) {
      ASSERT_TRUE(file.contains(section) && file[section].contains(key)) << section << "." << key;
      EXPECT_FALSE(file[section][key].value("note", "").empty()) << section << "." << key;
      EXPECT_FALSE(file[section][key].value("unit", "").empty()) << section << "." << key;
    }
  }
}

TEST(Config, BadValuesAreRejectedNamingTheKeyAndTheValue) {
  EXPECT_EQ(Rejection([](SimulationConfig& c) { c.plant.arm_inertia = -0.05; }),
            "plant.arm_inertia must be >= 0, while -0.05 was given");
  EXPECT_EQ(Rejection([](SimulationConfig& c) { c.control.sample_time = 0.0; }),
            "control.sample_time must be > 0, while 0 was given");
  EXPECT_EQ(Rejection([](SimulationConfig& c) { ApplyConfigOverride("plant.arm_mass=nan", &c); }),
            "plant.arm_mass must be a finite number, while 'nan' was given");
  EXPECT_EQ(Rejection([](SimulationConfig& c) { ApplyConfigOverride("plant.arm_mass=1e400", &c); }),
            "plant.arm_mass must be a finite number, while '1e400' was given");
  // A JSON text cannot hold NaN, but a document built in code can.
  EXPECT_EQ(Rejection([](SimulationConfig& c) {
              const nlohmann::json json = {{"plant", {{"arm_mass", std::nan("")}}}};
              ApplyConfigJson(json, "built", &c);
            }),
            "built: plant.arm_mass must be a finite number, while NaN or infinity was given");
  EXPECT_EQ(Rejection([](SimulationConfig& c) { c.control.substeps = 0; }),
            "control.substeps must be >= 1, while 0 was given");
  EXPECT_EQ(Rejection([](SimulationConfig& c) { c.controller = "lqr"; }),
            "controller.kind must be one of anftsm, smc, tsm, ntsm, pid, while 'lqr' was given");
}

TEST(Config, TooLongASubstepForTheStictionSlopeIsRejected) {
  const std::string message = Rejection([](SimulationConfig& c) {
    c.control.substeps = 1;
    c.control.sample_time = 0.01;
  });
  EXPECT_NE(message.find("control.substeps = 1"), std::string::npos) << message;
}

TEST(Config, OverridesAndFilesRejectUnknownKeysAndWrongTypes) {
  SimulationConfig config;
  EXPECT_THROW(ApplyConfigOverride("plant.inertia=0.05", &config), std::invalid_argument);
  try {
    ApplyConfigOverride("plant.payload=heavy", &config);
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(), "plant.payload must be a number, while 'heavy' was given");
  }
  ApplyConfigOverride("plant.payload=1.5", &config);
  EXPECT_EQ(config.plant.payload, 1.5);
  ApplyConfigOverride("anftsm.switching=sgn", &config);
  EXPECT_EQ(config.anftsm.switching.kind, SwitchingFunction::Kind::kSign);

  const nlohmann::json unknown = {{"plant", {{"mass_of_moon", 7.3e22}}}};
  try {
    ApplyConfigJson(unknown, "my.json", &config);
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("my.json: unknown key 'plant.mass_of_moon'"), std::string::npos);
  }
  // A slip of a key is named with the key it may be.
  try {
    ApplyConfigOverride("plant.payloda=1", &config);
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()),
              "unknown key 'plant.payloda' (did you mean plant.payload? the keys are those of "
              "data/picking_manipulator.json)");
  }
  // A section must hold keys: a known one given a value says so, an unknown one is named
  // with the section it may be.
  const struct {
    nlohmann::json json;
    std::string message;
  } sections[] = {
      {{{"plant", 3}},
       "my.json: section 'plant' must be an object of keys, as in data/picking_manipulator.json"},
      {{{"plnt", 3}},
       "my.json: unknown section 'plnt' (did you mean plant? the sections are those of "
       "data/picking_manipulator.json)"},
  };
  for (const auto& section : sections) {
    try {
      ApplyConfigJson(section.json, "my.json", &config);
      ADD_FAILURE() << "no exception for " << section.json.dump();
    } catch (const std::invalid_argument& error) {
      EXPECT_EQ(std::string(error.what()), section.message);
    }
  }
  const nlohmann::json wrong = {{"control", {{"substeps", {{"value", 2.5}}}}}};
  EXPECT_THROW(ApplyConfigJson(wrong, "my.json", &config), std::invalid_argument);
}

// A whole number written as a JSON writer may put it (4.0, 1e3) is read as that number;
// 2.5, a negative seed and an int beyond 2^31 are not whole numbers of their key.
TEST(Config, WholeNumbersMayBeWrittenAsFloats) {
  SimulationConfig config;
  ApplyConfigJson(nlohmann::json::parse(R"({"control": {"substeps": 4.0},
                                            "scenario": {"seed": 1e3}})"),
                  "my.json", &config);
  EXPECT_EQ(config.control.substeps, 4);
  EXPECT_EQ(config.scenario.seed, 1000u);
  for (const char* text : {R"({"control": {"substeps": 2.5}})", R"({"control": {"substeps": 3e9}})",
                           R"({"scenario": {"seed": -1}})", R"({"scenario": {"seed": -1.0}})"}) {
    EXPECT_THROW(ApplyConfigJson(nlohmann::json::parse(text), "my.json", &config),
                 std::invalid_argument)
        << text;
  }
}

// frictune reads SI units only: a value whose "unit" names another is refused, not
// misread as if it were in the SI unit; the SI unit itself, or none, reads.
TEST(Config, AUnitOtherThanTheKeysIsRefused) {
  SimulationConfig config;
  try {
    ApplyConfigJson(nlohmann::json::parse(R"({"plant": {"payload": {"value": 1, "unit": "g"}}})"),
                    "my.json", &config);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(),
                 "my.json: plant.payload is read in kg, while its \"unit\" says \"g\": give the "
                 "value in kg (or leave \"unit\" out)");
  }
  ApplyConfigJson(nlohmann::json::parse(R"({"plant": {"payload": {"value": 1.5, "unit": "kg"},
                                                      "arm_mass": {"value": 1.2}}})"),
                  "my.json", &config);
  EXPECT_EQ(config.plant.payload, 1.5);
  EXPECT_EQ(config.plant.arm_mass, 1.2);
}

// Every key's unit is the one data/picking_manipulator.json gives it, so that the bundled
// file, and any copy of it, reads.
TEST(Config, TheBundledFileReadsWithItsUnits) {
  SimulationConfig config;
  const nlohmann::json file = ReadJsonFile(testing::SourcePath("data/picking_manipulator.json"));
  std::size_t keys = 0;
  for (const ConfigField& field : ConfigFields(config)) {
    const std::string section = field.key.substr(0, field.key.find('.'));
    const std::string name = field.key.substr(field.key.find('.') + 1);
    ASSERT_TRUE(file.contains(section) && file.at(section).contains(name)) << field.key;
    EXPECT_EQ(file.at(section).at(name).at("unit").get<std::string>(), field.unit) << field.key;
    ++keys;
  }
  EXPECT_EQ(keys, 86u);
  EXPECT_NO_THROW(ApplyConfigJson(file, "data/picking_manipulator.json", &config));
}

// Found by fuzzing (fuzz/corpus/command_line/regression_set_switching_not_utf8): a value
// that is not UTF-8 made the message's JSON dump throw a JSON error instead of the
// std::invalid_argument of a bad value, and a string setting kept it, so writing the
// configuration as JSON threw later.
TEST(Config, AValueThatIsNotUtf8IsRefusedAsABadValue) {
  SimulationConfig config;
  try {
    ApplyConfigOverride("tsm.switching=\x90\x90sgn", &config);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()).rfind("tsm.switching must be sat or sgn", 0), 0u);
  }
  try {
    ApplyConfigOverride("friction.model=fit\xff.json", &config);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(),
                 "friction.model must be UTF-8 text, while \"fit\xEF\xBF\xBD.json\" was given");
  }
  EXPECT_EQ(config.friction_model, "paper-table2");
  ConfigToJson(config).dump();  // and what is kept can be written
}

}  // namespace
}  // namespace frictune
