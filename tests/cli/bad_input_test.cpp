// The bad-input corpus (tests/data/bad/cases.tsv): every malformed file is refused by the tool
// with its exit code, one line that names the file and says what is wrong, and no output.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../test_support.hpp"

namespace coex {

namespace {

struct BadInput {
    std::string file;     ///< relative to tests/data/bad
    std::string command;  ///< {in}: the file, {out}: an output path that must not appear
    int exit_code = 0;
    std::string fragment;  ///< part of the message the tool must print
};

// gtest prints the file instead of the bytes of the struct.
void PrintTo(const BadInput& c, std::ostream* os) { *os << c.file; }

std::string corpus_dir() { return test::data_path("bad"); }

std::vector<BadInput> read_cases() {
    std::vector<BadInput> cases;
    std::ifstream in(corpus_dir() + "/cases.tsv");
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream fields(line);
        BadInput c;
        std::string code;
        std::getline(fields, c.file, '\t');
        std::getline(fields, c.command, '\t');
        std::getline(fields, code, '\t');
        std::getline(fields, c.fragment);
        c.exit_code = std::stoi(code);
        cases.push_back(c);
    }
    return cases;
}

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
    for (std::size_t pos = text.find(from); pos != std::string::npos; pos = text.find(from, pos + to.size()))
        text.replace(pos, from.size(), to);
    return text;
}

}  // namespace

class BadInputCorpus : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputCorpus, RefusedWithExitCodeOneLineNamingTheFileAndNoOutput) {
    const BadInput& c = GetParam();
    test::TempDir dir;
    const std::string out = dir.file("out");
    const std::string in = corpus_dir() + "/" + c.file;
    ASSERT_TRUE(std::filesystem::exists(in)) << in;
    const test::CliResult r = test::run_cli(replace_all(replace_all(c.command, "{in}", in), "{out}", out));
    EXPECT_EQ(r.code, c.exit_code) << r.output;
    EXPECT_NE(r.output.find(c.fragment), std::string::npos) << "expected '" << c.fragment << "' in: " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    // The file at fault is named: the input itself or a file it refers to, in the corpus folder.
    EXPECT_NE(r.output.find(corpus_dir() + "/"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << "an output was written for " << c.file;
}

// The corpus is large enough to mean something and names each file once.
TEST(BadInputCorpusTable, HasAtLeastFortyDistinctFiles) {
    const std::vector<BadInput> cases = read_cases();
    std::vector<std::string> files;
    for (const BadInput& c : cases) files.push_back(c.file);
    std::sort(files.begin(), files.end());
    EXPECT_EQ(std::adjacent_find(files.begin(), files.end()), files.end());
    EXPECT_GE(cases.size(), 40u);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInputCorpus, ::testing::ValuesIn(read_cases()), [](const auto& param_info) {
    std::string name = param_info.param.file;
    std::replace_if(name.begin(), name.end(), [](char ch) { return !std::isalnum(static_cast<unsigned char>(ch)); }, '_');
    return name;
});

}  // namespace coex
