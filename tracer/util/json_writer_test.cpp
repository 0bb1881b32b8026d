#include "tracer/util/json_writer.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <stdexcept>

namespace aperture {
namespace {

TEST(JsonWriter, SmallDocumentExactText) {
    JsonWriter w;
    w.BeginObject();
    w.Key("scene").Value("cornell.txt");
    w.Key("spp").Value(int64_t{4096});
    w.Key("samples").Value(uint64_t{18446744073709551615u});
    w.Key("seconds").Value(12.5);
    w.Key("converged").Value(false);
    w.Key("noise").Value(std::numeric_limits<double>::quiet_NaN());
    w.Key("frames").BeginArray();
    w.Value(0).Value(-3);
    w.BeginObject().Key("x").Value(0.1).EndObject();
    w.EndArray();
    w.Key("empty_object").BeginObject().EndObject();
    w.Key("empty_array").BeginArray().EndArray();
    w.EndObject();
    EXPECT_EQ(w.Text(),
              "{\n"
              "  \"scene\": \"cornell.txt\",\n"
              "  \"spp\": 4096,\n"
              "  \"samples\": 18446744073709551615,\n"
              "  \"seconds\": 12.5,\n"
              "  \"converged\": false,\n"
              "  \"noise\": null,\n"
              "  \"frames\": [\n"
              "    0,\n"
              "    -3,\n"
              "    {\n"
              "      \"x\": 0.1\n"
              "    }\n"
              "  ],\n"
              "  \"empty_object\": {},\n"
              "  \"empty_array\": []\n"
              "}\n");
}

TEST(JsonWriter, StringEscaping) {
    EXPECT_EQ(JsonWriter::Quote("plain"), "\"plain\"");
    EXPECT_EQ(JsonWriter::Quote("a\"b\\c"), "\"a\\\"b\\\\c\"");
    EXPECT_EQ(JsonWriter::Quote("\n\r\t\b\f"), "\"\\n\\r\\t\\b\\f\"");
    EXPECT_EQ(JsonWriter::Quote(std::string_view("\x01\x1f\x7f\0", 4)),
              "\"\\u0001\\u001f\\u007f\\u0000\"");
    EXPECT_EQ(JsonWriter::Quote("caf\xc3\xa9 /"), "\"caf\xc3\xa9 /\"");  // UTF-8 untouched
    JsonWriter w;
    w.BeginObject().Key("we\"ird").Value("x\\y").EndObject();
    EXPECT_EQ(w.Text(), "{\n  \"we\\\"ird\": \"x\\\\y\"\n}\n");
}

TEST(JsonWriter, NumbersAreShortestAndNonFiniteIsNull) {
    auto one = [](double v) {
        JsonWriter w;
        w.Value(v);
        return w.Text();
    };
    EXPECT_EQ(one(1.0), "1\n");
    EXPECT_EQ(one(0.1), "0.1\n");
    EXPECT_EQ(one(-2.5e-300), "-2.5e-300\n");
    EXPECT_EQ(one(1.0 / 3.0), "0.3333333333333333\n");
    EXPECT_EQ(one(std::numeric_limits<double>::infinity()), "null\n");
    EXPECT_EQ(one(-std::numeric_limits<double>::infinity()), "null\n");
    JsonWriter w;
    w.BeginArray()
        .Value(size_t{7})
        .Value(int64_t{-9223372036854775807 - 1})
        .Value(true)
        .Null()
        .EndArray();
    EXPECT_EQ(w.Text(), "[\n  7,\n  -9223372036854775808,\n  true,\n  null\n]\n");
}

TEST(JsonWriter, MisuseThrows) {
    {
        JsonWriter w;
        w.BeginObject();
        EXPECT_THROW(w.Value(1), std::logic_error);  // no key
    }
    {
        JsonWriter w;
        EXPECT_THROW(w.Key("k"), std::logic_error);  // not in an object
    }
    {
        JsonWriter w;
        w.BeginArray();
        EXPECT_THROW(w.EndObject(), std::logic_error);
        EXPECT_THROW(w.Text(), std::logic_error);  // unfinished
    }
    {
        JsonWriter w;
        w.BeginObject().Key("a");
        EXPECT_THROW(w.Key("b"), std::logic_error);
        EXPECT_THROW(w.EndObject(), std::logic_error);
    }
    {
        JsonWriter w;
        w.Value(1);
        EXPECT_THROW(w.Value(2), std::logic_error);  // one top-level value only
        EXPECT_TRUE(w.Complete());
    }
}

}  // namespace
}  // namespace aperture
