// The nn runtime: parity with PyTorch on committed golden vectors, hand-computed op semantics,
// and one clear error (never a crash) for every kind of bad file.
#include "wdt/nn/model.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>

#include "nn_test_util.hpp"
#include "wdt/core/error.hpp"
#include "wdt/core/file_io.hpp"
#include "wdt/nn/wdtm_file.hpp"

namespace wdt {
namespace {

using Json = nlohmann::json;
using test::golden;
using test::nn_data;
using test::replay_error;

constexpr double kTol = 1e-5;

// ---------------------------------------------------------------------------------------------
// Parity with PyTorch.

class Parity : public ::testing::TestWithParam<const char*> {};

TEST_P(Parity, MatchesPyTorchBatchedAndPerAgent) {
  WDT_SKIP_UNLESS_FORCED_ISA_RUNS();
  const std::string arch = GetParam();
  auto model = load_model(nn_data(arch + ".wdtm"));
  const Json g = golden(arch);
  const double err_batched = replay_error(model, g, false);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", err_batched);
  RecordProperty("max_abs_error", buf);
  EXPECT_LT(err_batched, kTol) << "batched";
  EXPECT_LT(replay_error(model, g, true), kTol) << "one agent at a time";
}

TEST_P(Parity, OneChangedWeightByteBreaksParity) {
  WDT_SKIP_UNLESS_FORCED_ISA_RUNS();
  const std::string arch = GetParam();
  const std::string bytes = read_file(nn_data(arch + ".wdtm"));
  WdtmContainer c = parse_wdtm_container(bytes, arch);
  // Locate the first weight matrix (not a normalisation vector) and flip a high mantissa bit of
  // its first element: a valid float, changed by a sizeable factor.
  auto original = load_model_from_bytes(bytes, arch);
  const Json m = Json::parse(c.manifest);
  std::size_t offset = 0;
  for (const auto& t : m.at("tensors"))
    if (t.at("shape").size() >= 2) {
      offset = t.at("offset").get<std::size_t>();
      break;
    }
  c.data[offset + 2] = static_cast<char>(c.data[offset + 2] ^ 0x40);
  auto changed = load_model_from_bytes(write_wdtm_container(c.manifest, c.data), arch);
  EXPECT_GT(replay_error(changed, golden(arch)), 1e-3);
  EXPECT_LT(replay_error(original, golden(arch)), kTol);
}

INSTANTIATE_TEST_SUITE_P(Architectures, Parity, ::testing::Values("mlp", "gru_ac", "conv"));

TEST(NnModel, ExposesLayoutAndMetadata) {
  auto m = load_model(nn_data("gru_ac.wdtm"));
  ASSERT_EQ(m->inputs().size(), 2u);
  EXPECT_EQ(m->inputs()[0].name, "wireless");
  EXPECT_EQ(m->inputs()[0].size, 15);
  EXPECT_EQ(m->inputs()[0].offset.size(), 15u);
  EXPECT_EQ(m->inputs()[1].name, "pose");
  ASSERT_EQ(m->states().size(), 1u);
  EXPECT_EQ(m->states()[0].size, 16);
  ASSERT_EQ(m->outputs().size(), 2u);
  EXPECT_EQ(m->outputs()[0].name, "actor");
  EXPECT_EQ(m->outputs()[0].size, 3);
  EXPECT_EQ(m->outputs()[1].name, "critic");
  EXPECT_EQ(m->outputs()[1].size, 1);
  ASSERT_NE(m->tensor("gru.weight_ih"), nullptr);
  EXPECT_EQ(m->tensor("gru.weight_ih")->shape, (std::vector<int>{48, 24}));
  EXPECT_NE(m->metadata_json().find("\"fixture\":\"gru_ac\""), std::string::npos) << m->metadata_json();
}

TEST(NnModel, ResetZeroesOnlyTheGivenAgent) {
  auto m = load_model(nn_data("gru_ac.wdtm"));
  ModelState st(*m, 3);
  for (int i = 0; i < 48; ++i) st.slot(0)[i] = 1.0f + static_cast<float>(i);
  st.reset(1);
  EXPECT_EQ(st.slot(0)[15], 16.0f);
  for (int i = 16; i < 32; ++i) EXPECT_EQ(st.slot(0)[i], 0.0f);
  EXPECT_EQ(st.slot(0)[32], 33.0f);
}

TEST(NnModel, ForwardRejectsBadInputs) {
  auto m = load_model(nn_data("mlp.wdtm"));
  Evaluator ev(m, 1);
  ModelState st(*m, 1);
  std::map<std::string, std::vector<float>> in{{"wireless", std::vector<float>(15)}, {"odom", std::vector<float>(3)}};
  EXPECT_THROW(ev.forward(in, st), Error);
  in["odom"].resize(4);
  EXPECT_NO_THROW(ev.forward(in, st));
  in["extra"] = {};
  EXPECT_THROW(ev.forward(in, st), Error);
}

// ---------------------------------------------------------------------------------------------
// Hand-computed semantics, independent of PyTorch.

std::string f32_bytes(std::initializer_list<float> v) {
  std::string s(v.size() * 4, '\0');
  std::memcpy(s.data(), std::data(v), s.size());
  return s;
}

TEST(NnOps, GruCellFollowsPyTorchEquations) {
  WDT_SKIP_UNLESS_FORCED_ISA_RUNS();
  // One unit; weights chosen so every gate is away from saturation.
  const float wi[3] = {0.5f, -0.3f, 0.8f}, wh[3] = {0.2f, 0.4f, -0.6f};
  const float bi[3] = {0.1f, 0.05f, -0.2f}, bh[3] = {-0.1f, 0.3f, 0.25f};
  const std::string data = f32_bytes({wi[0], wi[1], wi[2], wh[0], wh[1], wh[2], bi[0], bi[1], bi[2], bh[0], bh[1], bh[2]});
  const std::string manifest = R"({"format":"wdtm","inputs":[{"name":"x","shape":[1]}],
    "states":[{"name":"h","size":1,"update":"h1"}],
    "ops":[{"op":"GRUCell","inputs":["x","h"],"outputs":["h1"],"weight_ih":"wi","weight_hh":"wh","bias_ih":"bi","bias_hh":"bh"}],
    "outputs":["h1"],
    "tensors":[{"name":"wi","shape":[3,1],"offset":0},{"name":"wh","shape":[3,1],"offset":12},
               {"name":"bi","shape":[3],"offset":24},{"name":"bh","shape":[3],"offset":36}]})";
  auto m = load_model_from_bytes(write_wdtm_container(manifest, data), "gru.wdtm");
  Evaluator ev(m);
  ModelState st(*m, 1);
  double h = 0.0;
  for (const double x : {1.5, -0.7, 2.0}) {
    auto sig = [](double v) { return 1.0 / (1.0 + std::exp(-v)); };
    const double r = sig(wi[0] * x + bi[0] + wh[0] * h + bh[0]);
    const double z = sig(wi[1] * x + bi[1] + wh[1] * h + bh[1]);
    const double n = std::tanh(wi[2] * x + bi[2] + r * (wh[2] * h + bh[2]));
    h = (1.0 - z) * n + z * h;
    auto out = ev.forward({{"x", {static_cast<float>(x)}}}, st);
    EXPECT_NEAR(out.at("h1")[0], h, 1e-6);
    EXPECT_NEAR(st.slot(0)[0], h, 1e-6);
  }
}

TEST(NnOps, LinearEluSoftmaxSigmoidTanhByHand) {
  WDT_SKIP_UNLESS_FORCED_ISA_RUNS();
  // y = W x + b = [1*1 + 2*(-2) + 0.5, 3*1 + 4*(-2) - 0.5] = [-2.5, -5.5]
  const std::string manifest = R"({"format":"wdtm","inputs":[{"name":"x","shape":[2],"offset":"o","scale":"s"}],
    "ops":[{"op":"Linear","inputs":["x"],"outputs":["y"],"weight":"w","bias":"b"},
           {"op":"ELU","inputs":["y"],"outputs":["e"],"alpha":0.5},
           {"op":"Softmax","inputs":["y"],"outputs":["p"]},
           {"op":"Sigmoid","inputs":["y"],"outputs":["g"]},
           {"op":"Tanh","inputs":["y"],"outputs":["t"]},
           {"op":"ReLU","inputs":["x"],"outputs":["r"]}],
    "outputs":["e","p","g","t","r"],
    "tensors":[{"name":"w","shape":[2,2],"offset":0},{"name":"b","shape":[2],"offset":16},
               {"name":"o","shape":[2],"offset":24},{"name":"s","shape":[2],"offset":32}]})";
  // Raw input [3, 2] normalised with offset [2, 4], scale [1, -1] -> x = [1, -2] wait: (2-4)*-1 = 2.
  const std::string data = f32_bytes({1, 2, 3, 4, 0.5f, -0.5f, 2, 4, 1, 1});
  auto m = load_model_from_bytes(write_wdtm_container(manifest, data), "ops.wdtm");
  Evaluator ev(m);
  ModelState st(*m, 1);
  auto out = ev.forward({{"x", {3.0f, 2.0f}}}, st);  // (3-2)*1 = 1, (2-4)*1 = -2
  const double y0 = -2.5, y1 = -5.5;
  EXPECT_NEAR(out.at("e")[0], 0.5 * (std::exp(y0) - 1), 1e-6);
  EXPECT_NEAR(out.at("e")[1], 0.5 * (std::exp(y1) - 1), 1e-6);
  const double p0 = 1.0 / (1.0 + std::exp(y1 - y0));
  EXPECT_NEAR(out.at("p")[0], p0, 1e-6);
  EXPECT_NEAR(out.at("p")[1], 1.0 - p0, 1e-6);
  EXPECT_NEAR(out.at("g")[1], 1.0 / (1.0 + std::exp(5.5)), 1e-6);
  EXPECT_NEAR(out.at("t")[0], std::tanh(y0), 1e-6);
  EXPECT_EQ(out.at("r")[0], 1.0f);
  EXPECT_EQ(out.at("r")[1], 0.0f);
}

TEST(NnOps, Conv2dStridePaddingAndFlattenOrderByHand) {
  WDT_SKIP_UNLESS_FORCED_ISA_RUNS();
  // Input 1x3x3 = 1..9, kernel 2x2 of [1, 10; 100, 1000], stride 2, padding 1 -> output 1x2x2.
  // Output (oy, ox) sees input rows 2oy-1..2oy, cols 2ox-1..2ox (zero outside).
  const std::string manifest = R"({"format":"wdtm","inputs":[{"name":"m","shape":[1,3,3]}],
    "ops":[{"op":"Conv2d","inputs":["m"],"outputs":["c"],"weight":"w","bias":"b","stride":[2,2],"padding":[1,1]},
           {"op":"Flatten","inputs":["c"],"outputs":["f"]},
           {"op":"Concat","inputs":["f","f"],"outputs":["cc"]}],
    "outputs":["cc"],
    "tensors":[{"name":"w","shape":[1,1,2,2],"offset":0},{"name":"b","shape":[1],"offset":16}]})";
  auto m = load_model_from_bytes(write_wdtm_container(manifest, f32_bytes({1, 10, 100, 1000, 0.5f})), "conv.wdtm");
  Evaluator ev(m, 2);
  ModelState st(*m, 2);
  std::vector<float> in(18);
  for (int i = 0; i < 9; ++i) in[static_cast<std::size_t>(i)] = static_cast<float>(i + 1);
  for (int i = 9; i < 18; ++i) in[static_cast<std::size_t>(i)] = -1.0f;  // second agent
  auto out = ev.forward({{"m", in}}, st).at("cc");
  // (0,0): only input(0,0)=1 under kernel (1,1) -> 1000. (0,1): inputs (0,1)=2,(0,2)=3 under
  // kernel (1,0),(1,1) -> 200+3000. (1,0): (1,0)=4,(2,0)=7 -> 10*4+1000*7. (1,1): 5,6,8,9 -> 5+60+800+9000.
  const std::vector<float> want{1000.5f, 3200.5f, 7040.5f, 9865.5f};
  ASSERT_EQ(out.size(), 16u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_FLOAT_EQ(out[i], want[i]);
    EXPECT_FLOAT_EQ(out[i + 4], want[i]);  // concat of f with itself
  }
  EXPECT_FLOAT_EQ(out[8], -1000.0f + 0.5f);      // agent 2, (0,0)
  EXPECT_FLOAT_EQ(out[11], -1111.0f + 0.5f);     // agent 2, (1,1)
}

// ---------------------------------------------------------------------------------------------
// Bad files: one clear message each, never a crash.

std::string load_error(const std::string& bytes) {
  try {
    load_model_from_bytes(bytes, "bad.wdtm");
  } catch (const Error& e) {
    return e.what();
  }
  return "<loaded>";
}

std::string edit_manifest(const std::string& bytes, const std::function<void(Json&)>& fn) {
  WdtmContainer c = parse_wdtm_container(bytes, "fixture");
  Json j = Json::parse(c.manifest);
  fn(j);
  return write_wdtm_container(j.dump(), c.data);
}

Json& tensor_entry(Json& m, const std::string& name) {
  for (auto& t : m.at("tensors"))
    if (t.at("name") == name) return t;
  throw std::runtime_error("no tensor " + name);
}

class BadFile : public ::testing::Test {
 protected:
  std::string mlp = read_file(nn_data("mlp.wdtm"));
  std::string conv = read_file(nn_data("conv.wdtm"));
};

TEST_F(BadFile, MissingFile) {
  try {
    load_model("/nonexistent/model.wdtm");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/model.wdtm: cannot open file for reading");
  }
}

TEST_F(BadFile, EveryTruncationIsRejected) {
  EXPECT_EQ(load_error(""), "bad.wdtm: header: truncated: 0 bytes, not a .wdtm file");
  EXPECT_EQ(load_error(mlp.substr(0, 20)), "bad.wdtm: header: truncated: 20 bytes, header needs 32");
  EXPECT_EQ(load_error(mlp.substr(0, mlp.size() - 1)),
            "bad.wdtm: file: truncated: " + std::to_string(mlp.size() - 1) + " bytes, header announces " +
                std::to_string(mlp.size()));
  for (std::size_t n = 0; n < mlp.size(); ++n)
    EXPECT_NE(load_error(mlp.substr(0, n)).find("truncated"), std::string::npos) << n;
}

TEST_F(BadFile, HeaderFields) {
  std::string b = mlp;
  b[0] = 'X';
  EXPECT_EQ(load_error(b), "bad.wdtm: header.magic: bad magic (expected \"WDTM\")");
  b = mlp;
  b[4] = 2;
  EXPECT_EQ(load_error(b), "bad.wdtm: header.version: unknown version 2 (this runtime reads version 1)");
  b = mlp;
  std::swap(b[8], b[11]);
  std::swap(b[9], b[10]);
  EXPECT_EQ(load_error(b), "bad.wdtm: header.endianness: big-endian file; only little-endian is supported");
  b = mlp;
  b += '\0';
  EXPECT_EQ(load_error(b), "bad.wdtm: file: 1 unexpected trailing bytes");
  b = mlp;
  b[16] = static_cast<char>(0xFF);  // manifest length
  b[23] = 0x7F;
  EXPECT_EQ(load_error(b), "bad.wdtm: header.manifest_bytes: too large");
}

TEST_F(BadFile, EveryFlippedByteFailsTheChecksum) {
  for (std::size_t i = 32; i + 8 < mlp.size(); ++i) {
    std::string b = mlp;
    b[i] = static_cast<char>(b[i] ^ 0x01);
    const std::string msg = load_error(b);
    EXPECT_EQ(msg.rfind("bad.wdtm: checksum: mismatch (stored ", 0), 0u) << i << ": " << msg;
  }
}

TEST_F(BadFile, FlippedManifestBytesWithFixedChecksumNeverCrash) {
  WdtmContainer c = parse_wdtm_container(mlp, "fixture");
  int rejected = 0;
  for (std::size_t i = 0; i < c.manifest.size(); ++i) {
    std::string m = c.manifest;
    m[i] = static_cast<char>(m[i] ^ 0x20);
    const std::string msg = load_error(write_wdtm_container(m, c.data));
    if (msg != "<loaded>") {
      ++rejected;
      EXPECT_EQ(msg.rfind("bad.wdtm: ", 0), 0u) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos);
    }
  }
  EXPECT_GT(rejected, static_cast<int>(c.manifest.size()) / 2);
}

TEST_F(BadFile, UnknownOp) {
  auto b = edit_manifest(mlp, [](Json& m) { m["ops"][2]["op"] = "Gelu"; });
  EXPECT_EQ(load_error(b), "bad.wdtm: ops[2].op: unknown op 'Gelu'");
}

TEST_F(BadFile, UnknownKeyIsNotIgnored) {
  auto b = edit_manifest(conv, [](Json& m) { m["ops"][0]["dilation"] = 2; });
  EXPECT_EQ(load_error(b), "bad.wdtm: ops[0].dilation: unknown key (this runtime does not understand it)");
  b = edit_manifest(mlp, [](Json& m) { m["extras"] = nullptr; });
  EXPECT_EQ(load_error(b), "bad.wdtm: manifest.extras: unknown key (this runtime does not understand it)");
}

TEST_F(BadFile, TensorShapeDisagreesWithOp) {
  // fc1.weight is [32, 19]; declaring it [19, 32] keeps the byte count but breaks the Linear.
  auto b = edit_manifest(mlp, [](Json& m) { Json& shape = tensor_entry(m, "fc1.weight")["shape"];
                                            shape = Json::array({shape[1], shape[0]}); });
  EXPECT_EQ(load_error(b),
            "bad.wdtm: ops[1] (Linear).weight: shape mismatch: tensor 'fc1.weight' is [19,32], the op needs [out,19]");
  b = edit_manifest(mlp, [](Json& m) { tensor_entry(m, "fc1.bias")["shape"][0] = 31; });
  EXPECT_EQ(load_error(b),
            "bad.wdtm: ops[1] (Linear).bias: shape mismatch: tensor 'fc1.bias' is [31], the op needs [32]");
  b = edit_manifest(mlp, [](Json& m) { tensor_entry(m, "fc1.weight")["offset"] = 100000000; });
  EXPECT_NE(load_error(b).find("bad.wdtm: tensors[fc1.weight]: shape [32,19] at offset 100000000 runs past"),
            std::string::npos);
}

TEST_F(BadFile, NonFiniteWeights) {
  WdtmContainer c = parse_wdtm_container(mlp, "fixture");
  const Json m = Json::parse(c.manifest);
  std::size_t off = 0;
  for (const auto& t : m.at("tensors"))
    if (t.at("name") == "fc2.weight") off = t.at("offset").get<std::size_t>();
  for (const float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    std::string d = c.data;
    std::memcpy(d.data() + off + 4 * 7, &bad, 4);
    EXPECT_EQ(load_error(write_wdtm_container(c.manifest, d)),
              "bad.wdtm: tensors[fc2.weight]: non-finite weight (NaN or inf) at element 7");
  }
}

TEST_F(BadFile, GraphErrors) {
  auto b = edit_manifest(mlp, [](Json& m) { std::swap(m["ops"][0], m["ops"][1]); });
  EXPECT_EQ(load_error(b), "bad.wdtm: ops[0] (Linear).inputs[0]: value 'concat0' is not defined before use");
  b = edit_manifest(mlp, [](Json& m) { m["outputs"][0] = "nothing"; });
  EXPECT_EQ(load_error(b), "bad.wdtm: outputs[0]: value 'nothing' is not defined before use");
  b = edit_manifest(mlp, [](Json& m) {
    Json t = tensor_entry(m, "fc1.bias");
    t["name"] = "spare";
    m["tensors"].push_back(t);
  });
  EXPECT_EQ(load_error(b), "bad.wdtm: tensors[spare]: not used by any op or input");
  b = edit_manifest(mlp, [](Json& m) { m["ops"][1]["weight"] = "nope"; });
  EXPECT_EQ(load_error(b), "bad.wdtm: ops[1] (Linear).weight: tensor 'nope' not found in tensors");
  b = edit_manifest(conv, [](Json& m) { m["ops"][0]["inputs"][0] = "vec"; });
  EXPECT_EQ(load_error(b), "bad.wdtm: ops[0] (Conv2d).inputs[0]: value 'vec' has shape [5], Conv2d needs [C,H,W]");
  std::string gru = read_file(nn_data("gru_ac.wdtm"));
  b = edit_manifest(gru, [](Json& m) { m["states"][0]["update"] = "actor"; });
  EXPECT_EQ(load_error(b), "bad.wdtm: states[0].update: value 'actor' has shape [3], the state has size 16");
}

TEST_F(BadFile, BadJson) {
  WdtmContainer c = parse_wdtm_container(mlp, "fixture");
  auto bad = [&](const std::string& manifest) { return load_error(write_wdtm_container(manifest, c.data)); };
  // The text is 10 bytes long: the parser runs out at offset 10.
  EXPECT_EQ(bad("{\"format\":"),
            "bad.wdtm: manifest: invalid JSON: syntax error while parsing value - unexpected end of input; "
            "expected '[', '{', or a literal at byte 10");
  EXPECT_EQ(bad("[1,2]"), "bad.wdtm: manifest: expected a JSON object");
  EXPECT_EQ(bad(std::string(200, '[')), "bad.wdtm: manifest: invalid JSON: nesting deeper than 64");
  // Each of these is one line, starts with the file and names the problem with its byte offset.
  for (const char* text : {"{\"format\":\"wdtm\",}", "{\"format\":\"wdtm\"} x", "{/*c*/}", "{\"a\":01}",
                           "{\"a\":\"\x01\"}", "{\"a\":\"\\q\"}", "{\"a\":tru}", "{'a':1}", ""}) {
    const std::string msg = bad(text);
    EXPECT_EQ(msg.rfind("bad.wdtm: manifest: invalid JSON: ", 0), 0u) << text << " -> " << msg;
    EXPECT_NE(msg.find(" at byte "), std::string::npos) << text << " -> " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
  // Invalid UTF-8 (a lone continuation byte) and an unpaired surrogate escape are rejected.
  EXPECT_EQ(bad("{\"a\":\"\x80\"}").rfind("bad.wdtm: manifest: invalid JSON: ", 0), 0u);
  EXPECT_EQ(bad("{\"a\":\"\\ud800\"}").rfind("bad.wdtm: manifest: invalid JSON: ", 0), 0u);
  // A number that overflows a double is an error, not inf.
  EXPECT_EQ(bad("{\"a\":1e999}"), "bad.wdtm: manifest: invalid JSON: number overflow parsing '1e999'");
}

TEST_F(BadFile, DuplicateKeysAreRejectedAtEveryLevel) {
  // nlohmann alone would keep the last value; the loader must refuse instead, so that a file
  // never means different things to different readers.
  WdtmContainer c = parse_wdtm_container(mlp, "fixture");
  const std::size_t brace = c.manifest.find('{');
  std::string m = c.manifest;
  m.insert(brace + 1, "\"format\":\"wdtm\",");
  EXPECT_EQ(load_error(write_wdtm_container(m, c.data)), "bad.wdtm: manifest: invalid JSON: duplicate key 'format'");
  // Inside metadata too, which is otherwise free-form.
  auto b = edit_manifest(mlp, [](Json& j) { j["metadata"] = Json::object({{"k", Json::object({{"x", 1}})}}); });
  c = parse_wdtm_container(b, "fixture");
  m = c.manifest;
  const std::size_t x = m.find("{\"x\":1}");
  ASSERT_NE(x, std::string::npos) << m;
  m.replace(x, 7, "{\"x\":1,\"x\":2}");
  EXPECT_EQ(load_error(write_wdtm_container(m, c.data)), "bad.wdtm: manifest: invalid JSON: duplicate key 'x'");
  // The same key in two sibling objects is fine.
  m.replace(m.find("{\"x\":1,\"x\":2}"), 13, "[{\"x\":1},{\"x\":2}]");
  EXPECT_EQ(load_error(write_wdtm_container(m, c.data)), "<loaded>");
}

TEST_F(BadFile, NestingLimitIsExactly64) {
  // The manifest object and metadata are 2 levels; 62 arrays inside make 64 (accepted), 63 make 65.
  auto nested = [&](int arrays) {
    return edit_manifest(mlp, [arrays](Json& j) {
      Json v = Json::array();
      for (int i = 1; i < arrays; ++i) v = Json::array({v});
      j["metadata"] = Json::object({{"deep", v}});
    });
  };
  auto ok = load_model_from_bytes(nested(62), "deep.wdtm");
  EXPECT_EQ(ok->metadata_json(), "{\"deep\":" + std::string(62, '[') + std::string(62, ']') + "}");
  EXPECT_EQ(load_error(nested(63)), "bad.wdtm: manifest: invalid JSON: nesting deeper than 64");
}

TEST_F(BadFile, WrongTypesAndIntegerRanges) {
  auto offset_is = [&](const Json& v) {
    return load_error(edit_manifest(mlp, [&](Json& j) { tensor_entry(j, "fc1.weight")["offset"] = v; }));
  };
  const std::string range = "bad.wdtm: tensors[fc1.weight].offset: expected an integer in [0, 1073741824]";
  EXPECT_EQ(offset_is(-4), range);
  EXPECT_EQ(offset_is(2.5), range);
  EXPECT_EQ(offset_is("0"), range);
  EXPECT_EQ(offset_is(nullptr), range);
  EXPECT_EQ(offset_is(std::uint64_t{1} << 63), range);
  EXPECT_EQ(offset_is(Json::parse("1e300")), range);
  EXPECT_EQ(offset_is((std::int64_t{1} << 30) + 4), range);
  // An integral float is still an integer, as with the old reader (writers may emit "0.0").
  Json m = Json::parse(parse_wdtm_container(mlp, "fixture").manifest);
  const double real = tensor_entry(m, "fc1.weight")["offset"].get<double>();
  EXPECT_EQ(offset_is(real), "<loaded>");
  auto b = edit_manifest(mlp, [](Json& j) { j["ops"][1]["weight"] = 7; });
  EXPECT_EQ(load_error(b), "bad.wdtm: ops[1] (Linear).weight: expected a non-empty string");
  b = edit_manifest(mlp, [](Json& j) { j["ops"] = Json::object(); });
  EXPECT_EQ(load_error(b), "bad.wdtm: ops: expected an array");
  b = edit_manifest(mlp, [](Json& j) { j["format"] = "WDTM"; });
  EXPECT_EQ(load_error(b), "bad.wdtm: manifest.format: expected \"wdtm\"");
  b = edit_manifest(mlp, [](Json& j) { j["metadata"] = Json::array(); });
  EXPECT_EQ(load_error(b), "bad.wdtm: manifest.metadata: expected a JSON object");
  b = edit_manifest(mlp, [](Json& j) { j.erase("ops"); });
  EXPECT_EQ(load_error(b), "bad.wdtm: manifest.ops: missing");
}

TEST_F(BadFile, MetadataIsKeptAsCompactSortedJson) {
  auto b = edit_manifest(mlp, [](Json& j) {
    j["metadata"] = Json::parse(R"({"z": [1, 2.5, "t\u00e9"], "a": {"n": null, "b": true}})");
  });
  EXPECT_EQ(load_model_from_bytes(b, "meta.wdtm")->metadata_json(),
            "{\"a\":{\"b\":true,\"n\":null},\"z\":[1,2.5,\"t\u00e9\"]}");
  // Unknown keys are allowed inside metadata (and only there).
  b = edit_manifest(mlp, [](Json& j) { j["metadata"] = Json::object({{"anything", 1}}); });
  EXPECT_EQ(load_error(b), "<loaded>");
}

}  // namespace
}  // namespace wdt
