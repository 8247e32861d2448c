// read_requirement / case_requirement: a case's requirement is read from its README's
// "**Requirement.**" paragraph, so the README is its one home; a README without it is an error
// naming the file, never an empty requirement in the report.
#include "io/results.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace sph {
namespace {

std::string readme(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("sph_case_requirement_" + name + ".md");
  std::ofstream(path) << text;
  return path.string();
}

TEST(CaseRequirement, OneLineParagraphWithoutItsLabel) {
  const auto p = readme("one", "# Case\n\n**Requirement.** The solver shall stop.\n\n**Set-up.** A block.\n");
  EXPECT_EQ(read_requirement(p), "The solver shall stop.");
}

TEST(CaseRequirement, LinesJoinedUpToTheBlankLineAndMarkdownMarksDropped) {
  const auto p = readme("multi",
                        "# Case\n\n"
                        "**Requirement.** The solver shall reproduce `F = K delta^1.5`\n"
                        "   within **5 %**,  \n"
                        "1. at rest;\r\n"
                        "2. with each contact model.\n"
                        "\n"
                        "Run: `ctest -R case`.\n");
  EXPECT_EQ(read_requirement(p),
            "The solver shall reproduce F = K delta^1.5 within 5 %, 1. at rest; 2. with each contact model.");
}

TEST(CaseRequirement, LabelAloneOnItsLine) {
  const auto p = readme("label", "**Requirement.**\nThe block shall slide.\n\nMore.\n");
  EXPECT_EQ(read_requirement(p), "The block shall slide.");
}

TEST(CaseRequirement, MissingParagraphNamesTheFile) {
  // A differently labelled paragraph (a study's "**Requirement (of the study).**") is not it.
  const auto p = readme("none", "# Case\n\n**Requirement (of the study).** Report.\n\n**Reference.** A paper.\n");
  try {
    read_requirement(p);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("**Requirement.**"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_requirement(p + ".absent"), std::runtime_error);
  EXPECT_THROW(read_requirement(readme("empty", "**Requirement.**\n\nText.\n")), std::runtime_error);
}

TEST(CaseRequirement, CaseProgramExitsWithStatus2NamingTheFile) {
  const auto p = readme("exit", "# Case without a requirement\n");
  EXPECT_EXIT(case_requirement(p), ::testing::ExitedWithCode(2), "sph_case_requirement_exit.md");
}

// Every README a case program takes its requirement from (case_requirement(SPH_CASE_DIR ...)) has
// the paragraph: an edit that drops it fails here, not only when the case runs.
TEST(CaseRequirement, EveryCaseReadmeTheProgramsReadHasOne) {
  for (const char* dir :
       {"validation/bar_collapse", "validation/column_collapse", "validation/six_block_limit_equilibrium",
        "verification/block_stack", "verification/elastic_column", "verification/flat_stop",
        "verification/hertz_contact", "verification/mms", "verification/newmark_sliding_block",
        "verification/oscillating_plate", "verification/sliding_block", "verification/soil_collapse_demo",
        "verification/soil_wall_friction", "verification/time_step_study"}) {
    const std::string text = read_requirement(std::string(SPH_SOURCE_DIR) + "/" + dir + "/README.md");
    EXPECT_GT(text.size(), 40u) << dir;
    EXPECT_EQ(text.find("Run:"), std::string::npos) << dir << ": how to run it is not the requirement";
  }
}

}  // namespace
}  // namespace sph
