// SPDX-License-Identifier: MIT
// tessera-render's command line from its one table: every option in the usage, --name value and
// --name=value alike, flags without values, ranges and formats refused with the option's name, the
// engine's own rules, and the checks across options.
#include "app/cli/RenderArguments.h"

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>
#include <vector>

namespace tessera::app {
namespace {

struct Parsed {
  bool ok = false;
  std::string error;
  RenderArguments args;
};

Parsed parse(std::initializer_list<const char*> words) {
  std::vector<std::string> storage{"tessera-render"};
  storage.insert(storage.end(), words.begin(), words.end());
  std::vector<char*> argv;
  for (std::string& s : storage) argv.push_back(s.data());
  Parsed p;
  p.ok = parseRenderArguments(int(argv.size()), argv.data(), p.args, p.error);
  return p;
}

TEST(RenderArguments, UsageListsEveryOption) {
  const std::string usage = renderUsage();
  for (const char* name : {"-o, --output FILE", "--depth FILE.pfm", "--background R,G,B", "--alpha", "--save-volume FILE",
                           "--renderer NAME", "--threads N", "--size WxH", "--jitter", "--repeat N", "--stats",
                           "--brick-size N", "--subsample K", "--isa NAME", "--no-entry-points", "--no-cell-cache",
                           "--no-brick-skipping", "--no-gradient-cache", "--no-early-termination", "-h, --help",
                           "--version"})
    EXPECT_NE(usage.find(name), std::string::npos) << name;
  EXPECT_EQ(usage.rfind("Usage: tessera-render", 0), 0u);
}

TEST(RenderArguments, ValuesSeparateOrInline) {
  const Parsed a = parse({"s.json", "-o", "out.png", "--size", "64x48", "--threads", "3", "--isa", "scalar",
                          "--background", "0.1,0.2,1", "--repeat", "5", "--no-cell-cache", "--jitter"});
  ASSERT_TRUE(a.ok) << a.error;
  EXPECT_EQ(a.args.scene, "s.json");
  EXPECT_EQ(a.args.output, "out.png");
  EXPECT_EQ(*a.args.width, 64);
  EXPECT_EQ(*a.args.height, 48);
  EXPECT_EQ(*a.args.threads, 3);
  EXPECT_EQ(*a.args.isa, render::Isa::Scalar);
  EXPECT_EQ((*a.args.background)[2], 1.0);
  EXPECT_EQ(a.args.repeat, 5);
  EXPECT_TRUE(a.args.noCellCache);
  EXPECT_TRUE(a.args.jitter);
  const Parsed b = parse({"s.json", "--output=out.png", "--size=64x48", "--threads=3", "--repeat=5"});
  ASSERT_TRUE(b.ok) << b.error;
  EXPECT_EQ(b.args.output, a.args.output);
  EXPECT_EQ(*b.args.width, 64);
  EXPECT_EQ(b.args.repeat, 5);
  render::EngineOptions e;
  applyEngineOverrides(a.args, e);
  EXPECT_EQ(e.threads, 3);
  EXPECT_FALSE(e.cellCache);
  EXPECT_TRUE(e.entryPoints);
}

TEST(RenderArguments, BadArgumentsNameTheOptionAndTheReason) {
  EXPECT_EQ(parse({"s.json", "-o", "x.png", "--stats=1"}).error, "--stats takes no value");
  EXPECT_EQ(parse({"s.json", "-o"}).error, "-o needs a value");
  EXPECT_EQ(parse({"s.json", "-o", "x.png", "--frobnicate"}).error, "unknown option --frobnicate");
  EXPECT_EQ(parse({"s.json", "-o", "x.png", "--threads", "999"}).error,
            "--threads: expected an integer in [0, 256], got '999'");
  EXPECT_EQ(parse({"s.json", "-o", "x.png", "--repeat", "0"}).error,
            "--repeat: expected an integer in [1, 100000], got '0'");
  EXPECT_EQ(parse({"s.json", "-o", "x.png", "--size", "64"}).error,
            "--size: expected WxH with both in [1, 16384], got '64'");
  EXPECT_EQ(parse({"s.json", "-o", "x.png", "--background", "1,2,3"}).error,
            "--background: expected R,G,B with each in [0, 1], got '1,2,3'");
  EXPECT_EQ(parse({"s.json", "-o", "x.png", "--renderer", "gpu"}).error,
            "--renderer: expected engine or reference, got 'gpu'");
  EXPECT_EQ(parse({"s.json", "-o", "x.png", "--isa", "neon"}).error,
            "--isa: expected auto, scalar, avx2 or avx512, got 'neon'");
  EXPECT_NE(parse({"s.json", "--save-volume", "v.raw"}).error.find("must end in .nrrd or .nhdr"), std::string::npos);
  // The engine's own rules and the checks across options.
  EXPECT_NE(parse({"s.json", "-o", "x.png", "--brick-size", "24"}).error.find("engine option"), std::string::npos);
  EXPECT_NE(parse({"s.json", "-o", "x.exr", "--alpha"}).error.find(".png and .tif output only"), std::string::npos);
  EXPECT_NE(parse({"s.json", "-o", "x.png", "--depth", "d.png"}).error.find("must end in .pfm"), std::string::npos);
  EXPECT_EQ(parse({"-o", "x.png"}).error, "missing the scene file");
  EXPECT_EQ(parse({"a.json", "b.json", "-o", "x.png"}).error, "expected one scene file, got 2");
  EXPECT_NE(parse({"s.json"}).error.find("missing the output file"), std::string::npos);
}

TEST(RenderArguments, HelpVersionAndConversionNeedNoOutput) {
  EXPECT_TRUE(parse({"--help"}).args.help);
  EXPECT_TRUE(parse({"-h"}).ok);
  EXPECT_TRUE(parse({"--version"}).args.version);
  const Parsed c = parse({"s.json", "--save-volume", "v.nhdr"});
  EXPECT_TRUE(c.ok) << c.error;
  EXPECT_TRUE(c.args.output.empty());
}

}  // namespace
}  // namespace tessera::app
