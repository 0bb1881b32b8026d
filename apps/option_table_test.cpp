// The argument helper every subcommand parses with: typos get the nearest flag, values are
// checked by their option, the usage text comes from the same rows.
#include "apps/option_table.h"

#include <gtest/gtest.h>

namespace aperture {
namespace {

std::string Error(const std::vector<Option>& table, const std::vector<std::string>& args) {
    try {
        ParseArguments(table, args, nullptr);
    } catch (const UsageError& e) {
        return e.what();
    }
    return "";
}

TEST(OptionTable, ParsesValuesAndBareFlagsAndNamesWhatIsWrong) {
    int64_t n = 0;
    bool on = false;
    std::string text;
    std::vector<Option> table = {IntegerOption("--count", "N", &n, 1, 10, "how many"),
                                 FlagOption("--on", &on, "switch"),
                                 TextOption("--name", "TEXT", &text, "a name")};
    table[2].alias = "-n";
    ParseArguments(table, {"--count", "7", "--on", "-n", "x"}, nullptr);
    EXPECT_EQ(n, 7);
    EXPECT_TRUE(on);
    EXPECT_EQ(text, "x");
    EXPECT_EQ(Error(table, {"--count", "11"}), "--count expects an integer in [1, 10], got '11'");
    EXPECT_EQ(Error(table, {"--count"}), "--count needs a value (N)");
    EXPECT_EQ(Error(table, {"--cont", "3"}), "unknown option '--cont' (did you mean --count?)");
    EXPECT_EQ(Error(table, {"file.txt"}), "unexpected argument 'file.txt'");
    std::vector<std::string> positional;
    ParseArguments(table, {"a", "--on", "b"},
                   [&](const std::string& a) { positional.push_back(a); });
    EXPECT_EQ(positional, (std::vector<std::string>{"a", "b"}));
}

TEST(OptionTable, ChoicesListTheirNamesAndSuggestTheNearest) {
    enum class Fruit { Apple, Pear };
    static constexpr std::array<NamedChoice<Fruit>, 2> kFruit = {
        {{"apple", Fruit::Apple}, {"pear", Fruit::Pear}}};
    Fruit f = Fruit::Apple;
    const std::vector<Option> table = {
        ChoiceOption("--fruit", "NAME", kFruit, &f, "what to eat", "apple")};
    ParseArguments(table, {"--fruit", "pear"}, nullptr);
    EXPECT_EQ(f, Fruit::Pear);
    EXPECT_EQ(Error(table, {"--fruit", "peer"}),
              "--fruit expects apple or pear, got 'peer' (did you mean pear?)");
    EXPECT_EQ(FormatOptions(table),
              "  --fruit NAME           what to eat\n"
              "                         choices: apple or pear (default: apple)\n");
}

TEST(OptionTable, UsageLinesPutTheHelpInOneColumn) {
    bool b = false;
    std::vector<Option> table = {FlagOption("--a-very-long-flag-name", &b, "first\nsecond")};
    EXPECT_EQ(FormatOptions(table),
              "  --a-very-long-flag-name\n"
              "                         first\n"
              "                         second\n");
}

}  // namespace
}  // namespace aperture
