// C++ file statics are in the ELF only mangled (_ZL5ticks, or with LTO
// _ZL5count.lto_priv.0 when two translation units use the name): they are
// found by their plain name, and a plain name that fits two is an error
// naming both.
#include <gtest/gtest.h>

#include <string>

#include "cosim/elf_symbols.h"
#include "cosim/firmware_variables.h"
#include "cosim/input_error.h"
#include "fixture_path.h"

namespace cosim {
namespace {

TEST(ElfPlainNames, ACxxFileStaticIsFoundByItsPlainName) {
  const ElfSymbols symbols = ElfSymbols::Read(test::FixtureElf("enc_x4_static"));
  const auto mangled = symbols.Find("_ZL5ticks");
  ASSERT_TRUE(mangled);
  const auto plain = symbols.Find("ticks");
  ASSERT_TRUE(plain);
  EXPECT_EQ(plain->address, mangled->address);
  EXPECT_FALSE(plain->is_function);
  EXPECT_EQ(ResolveFirmwareVariable(symbols, "ticks").sram_address, mangled->address);
  // Functions too, as C++ spells them: a static handler is _ZL6onEdgev.
  const auto handler = symbols.Find("onEdge");
  ASSERT_TRUE(handler);
  EXPECT_TRUE(handler->is_function);
  EXPECT_EQ(handler->name, "_ZL6onEdgev");
}

TEST(ElfPlainNames, AnAmbiguousPlainNameIsAnErrorNamingTheCandidates) {
  const ElfSymbols symbols = ElfSymbols::Read(test::FixtureElf("two_statics"));
  try {
    (void)symbols.Find("count");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("2 symbols named 'count'"), std::string::npos) << what;
    EXPECT_NE(what.find("_ZL5count.lto_priv.0"), std::string::npos) << what;
    EXPECT_NE(what.find("_ZL5count.lto_priv.1"), std::string::npos) << what;
  }
  EXPECT_TRUE(symbols.Find("_ZL5count.lto_priv.1")) << "each by its ELF name";
  EXPECT_FALSE(symbols.Find("no_such_name"));
}

}  // namespace
}  // namespace cosim
