// RFC 4180 quoting: fields written by csv_field read back byte for byte through CsvReader.
#include "hoplab/core/csv_format.hpp"

#include <gtest/gtest.h>

#include "hoplab/core/errors.hpp"

namespace hoplab {
namespace {

using Fields = std::vector<std::string>;

std::vector<Fields> records(const std::string& text) {
  CsvReader reader(text, "test.csv");
  std::vector<Fields> out;
  Fields fields;
  while (reader.next(fields)) out.push_back(fields);
  return out;
}

TEST(CsvFormat, QuotesOnlyFieldsThatNeedIt) {
  EXPECT_EQ(csv_field("E_total"), "E_total");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_field("cr\r"), "\"cr\r\"");
}

TEST(CsvFormat, WrittenFieldsReadBackExactly) {
  const Fields names = {"t", "a,b",   "\"quoted\"", "line\nbreak", "crlf\r\nend",
                        "",  " pad ", "\xff\xfe",   "semi;colon"};
  std::string line;
  for (std::size_t i = 0; i < names.size(); ++i) line += (i ? "," : "") + csv_field(names[i]);
  auto read = records(line + "\n1,2\n");
  ASSERT_EQ(read.size(), 2u);
  // Unquoted fields are trimmed, so " pad " comes back as "pad"; everything else is exact.
  Fields expected = names;
  expected[6] = "pad";
  EXPECT_EQ(read[0], expected);
  EXPECT_EQ(read[1], (Fields{"1", "2"}));
}

TEST(CsvFormat, RecordsEndAtLfOrCrlfAndCountLines) {
  CsvReader reader("x,h\r\n\"multi\nline\",2\n\n3,4", "f.csv");
  Fields fields;
  ASSERT_TRUE(reader.next(fields));
  EXPECT_EQ(fields, (Fields{"x", "h"}));
  EXPECT_EQ(reader.line(), 1);
  ASSERT_TRUE(reader.next(fields));
  EXPECT_EQ(fields, (Fields{"multi\nline", "2"}));
  EXPECT_EQ(reader.line(), 2);
  ASSERT_TRUE(reader.next(fields));
  EXPECT_EQ(fields, (Fields{""}));  // the blank line
  EXPECT_EQ(reader.line(), 4);
  ASSERT_TRUE(reader.next(fields));
  EXPECT_EQ(fields, (Fields{"3", "4"}));
  EXPECT_EQ(reader.line(), 5);
  EXPECT_FALSE(reader.next(fields));
}

TEST(CsvFormat, MalformedQuotingIsAnInputErrorNamingTheLine) {
  try {
    records("x,h\n1,\"open\n2,3\n");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("test.csv:2 must close every quoted field"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(records("\"a\"b,c\n"), InputError);
  EXPECT_EQ(records("\"a\"  ,c\n").front(), (Fields{"a", "c"}));
}

}  // namespace
}  // namespace hoplab
