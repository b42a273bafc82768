#include <filesystem>

#include <gtest/gtest.h>

#include "run_cli.h"

using namespace pilepick::testing;
namespace fs = std::filesystem;

TEST(PileCli, SettledPileRendersAndIsReproducible) {
  TempDir dir;
  const std::string a = (dir.path() / "a.yaml").string(), b = (dir.path() / "b.yaml").string();
  const CliResult r = runPilepick("pile --objects 6 --seed 4 --classes soda_can,bowl,sponge --out " + a, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(runPilepick("pile --objects 6 --seed 4 --classes soda_can,bowl,sponge --out " + b, dir).exit_code, 0);
  std::ifstream fa(a), fb(b);
  const std::string ta((std::istreambuf_iterator<char>(fa)), {}), tb((std::istreambuf_iterator<char>(fb)), {});
  EXPECT_EQ(ta, tb);
  for (const char* name : {"tuna_can", "mug", "cereal_box"}) EXPECT_EQ(ta.find(name), std::string::npos);
  const CliResult render = runPilepick("render " + a + " --out " + (dir.path() / "frame").string(), dir);
  EXPECT_EQ(render.exit_code, 0) << render.err;
}

TEST(PileCli, UnknownClassIsBadInput) {
  TempDir dir;
  const CliResult r = runPilepick("pile --classes soda_can,cann --out " + (dir.path() / "p.yaml").string(), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.substr(0, 42), "--classes: cann: unknown class (known: chi");
  EXPECT_FALSE(fs::exists(dir.path() / "p.yaml"));
}
