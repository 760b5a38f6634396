// The CLI's parsers of option values (cli/option_values.h): what they accept and that everything else is BadOption.
#include <gtest/gtest.h>

#include "cli/option_values.h"
#include "core/error.h"

namespace hexref::cli {
namespace {

TEST(OptionValues, DomainParses) {
  const Box3 b = parse_domain("-1, 0,0.5,1,2 ,3");
  EXPECT_EQ(b.lo, (Vec3{-1, 0, 0.5}));
  EXPECT_EQ(b.hi, (Vec3{1, 2, 3}));
  for (const char* bad : {"", "1,2,3", "0,0,0,1,1,1,1", "0,0,0,1,1,x", "0,0,0,1,1,", "0,0,0,inf,1,1",
                          "0,0,nan,1,1,1", "1,0,0,1,1,1", "0,0,2,1,1,1", "0,0,0,1e999,1,1", "0;0;0;1;1;1"}) {
    try {
      parse_domain(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::BadOption) << bad;
    }
  }
}

TEST(OptionValues, SizesParseAndBadOnesAreRefused) {
  EXPECT_EQ(parse_bytes("4G", "--max-memory"), uint64_t(4) << 30);
  EXPECT_EQ(parse_bytes("512MiB", "--max-memory"), uint64_t(512) << 20);
  EXPECT_EQ(parse_bytes("1000", "--max-memory"), 1000u);
  for (const char* bad : {"", "G", "-1G", "0", "4X", "nan", "1e30T"})
    EXPECT_THROW(parse_bytes(bad, "--max-memory"), Error) << bad;
}

TEST(OptionValues, RoundingNamesRoundTripAndOthersAreRefused) {
  for (ToleranceRounding mode : {ToleranceRounding::Linear, ToleranceRounding::Log, ToleranceRounding::Floor})
    EXPECT_EQ(parse_rounding(rounding_name(mode)), mode);
  EXPECT_THROW(parse_rounding("nearest"), Error);
  EXPECT_THROW(parse_rounding("Linear"), Error);
}

}  // namespace
}  // namespace hexref::cli
