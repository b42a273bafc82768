// The bad-input catalogue (tests/bad_inputs/cases.tsv): every malformed file, read by the
// command that takes it, gives exit code 2, one line naming the file and the problem, and
// leaves no output behind.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "run_cli.h"

using namespace pilepick::testing;
namespace fs = std::filesystem;

namespace {

struct BadInput {
  std::string file, command, message;
};

std::vector<BadInput> catalogue() {
  std::vector<BadInput> cases;
  std::ifstream in(sourcePath("tests/bad_inputs/cases.tsv"));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    BadInput c;
    std::getline(fields, c.file, '\t');
    std::getline(fields, c.command, '\t');
    std::getline(fields, c.message, '\t');
    cases.push_back(c);
  }
  return cases;
}

std::string replaced(std::string text, const std::string& what, const std::string& with) {
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + with.size()))
    text.replace(at, what.size(), with);
  return text;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// Named by its file in test output.
void PrintTo(const BadInput& c, std::ostream* os) { *os << c.file; }

class BadInputs : public ::testing::TestWithParam<BadInput> {};

}  // namespace

TEST(BadInputs, TheCatalogueHoldsAtLeastSixtyCasesEachWithItsFile) {
  const std::vector<BadInput> cases = catalogue();
  EXPECT_GE(cases.size(), 60u);
  for (const BadInput& c : cases) {
    EXPECT_TRUE(fs::exists(sourcePath("tests/bad_inputs/" + c.file))) << c.file;
    EXPECT_FALSE(c.message.empty()) << c.file;
  }
}

TEST_P(BadInputs, IsRefusedInOneLineWithExitCode2AndNothingWritten) {
  const BadInput& c = GetParam();
  const TempDir dir;
  const std::string d = dir.path().string();
  for (const auto& e : fs::directory_iterator(sourcePath("tests/bad_inputs"))) {
    const fs::path to = dir.path() / e.path().filename();
    if (e.is_directory()) fs::create_directory(to);
    else std::ofstream(to, std::ios::binary) << replaced(slurp(e.path()), "{dir}", d);
  }
  const fs::path out = dir.path() / "out";
  std::string args = replaced(c.command, "{in}", "'" + d + "/" + c.file + "'");
  args = replaced(replaced(replaced(args, "{out}", out.string()), "{src}", sourcePath("")), "{dir}", d);
  const CliResult r = runPilepick(args, dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
  const std::string expected = replaced(c.message, "{dir}", d);
  EXPECT_EQ(r.err.substr(0, expected.size()), expected);
  EXPECT_FALSE(fs::exists(out)) << "output left behind";
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInputs, ::testing::ValuesIn(catalogue()),
                         [](const ::testing::TestParamInfo<BadInput>& info) {
                           std::string name;
                           for (const char ch : info.param.file) name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
                           return name;
                         });
