// Loading and validating a .wdtm model: container checks (wdtm_file.cpp), then the manifest,
// the tensors and the graph, each problem reported as one wdt::Error.
#include "wdt/nn/model.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <set>

#include "wdt/core/error.hpp"
#include "wdt/core/file_io.hpp"
#include "wdt/nn/wdtm_file.hpp"

namespace wdt {

using detail::NnOpSpec;
using Json = nlohmann::json;

const char* nn_op_name(NnOp op) {
  switch (op) {
    case NnOp::Linear: return "Linear";
    case NnOp::ReLU: return "ReLU";
    case NnOp::Tanh: return "Tanh";
    case NnOp::ELU: return "ELU";
    case NnOp::Sigmoid: return "Sigmoid";
    case NnOp::Softmax: return "Softmax";
    case NnOp::Concat: return "Concat";
    case NnOp::GRUCell: return "GRUCell";
    case NnOp::Conv2d: return "Conv2d";
    case NnOp::Flatten: return "Flatten";
  }
  return "?";
}

namespace {

// No single value or tensor may exceed this many floats (64 MiB): hostile manifests must not be
// able to request absurd workspaces.
constexpr std::int64_t kMaxElements = std::int64_t{1} << 24;
constexpr std::int64_t kMaxTotalElements = std::int64_t{1} << 26;  // all values together, per agent
constexpr std::size_t kMaxItems = 4096;  // ops, values, tensors

// Containers (objects, arrays) may nest this deep, the manifest object counting as 1: bounds
// the work and the recursion of anything walking the tree on hostile input.
constexpr int kMaxDepth = 64;

// nlohmann's what() is "[json.exception.<kind>.<id>] <text>"; keep only the text. Parse errors
// also carry "parse error at line L, column C: ", replaced by the byte offset we report.
std::string nlohmann_problem(const nlohmann::json::exception& e) {
  std::string what = e.what();
  if (what.rfind("[json.exception.", 0) == 0) {
    if (const auto p = what.find("] "); p != std::string::npos) what.erase(0, p + 2);
  }
  if (what.rfind("parse error", 0) == 0) {
    if (const auto p = what.find(": "); p != std::string::npos) what.erase(0, p + 2);
  }
  return what;
}

// Strict parse of the manifest text (RFC 8259: no comments, nothing after the value, valid
// UTF-8): nlohmann checks the syntax; the callback adds the two rules nlohmann does not
// enforce, the nesting limit and the rejection of duplicate keys (nlohmann would silently keep
// the last one, so two readers could disagree about the same file).
[[noreturn]] void json_fail(const std::string& file, const std::string& problem) {
  throw Error(file, "manifest", "invalid JSON: " + problem);
}

Json parse_manifest(std::string_view text, const std::string& file) {
  // One entry per open container: the keys seen so far (arrays keep an empty, unused set).
  std::vector<std::set<std::string>> open;
  const nlohmann::json::parser_callback_t check = [&](int depth, nlohmann::json::parse_event_t event, Json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    switch (event) {
      case Event::object_start:
      case Event::array_start:
        if (depth >= kMaxDepth) json_fail(file, "nesting deeper than " + std::to_string(kMaxDepth));
        open.emplace_back();
        break;
      case Event::object_end:
      case Event::array_end:
        if (!open.empty()) open.pop_back();
        break;
      case Event::key:
        if (!open.empty() && !open.back().insert(parsed.get_ref<const std::string&>()).second)
          json_fail(file, "duplicate key '" + parsed.get_ref<const std::string&>() + "'");
        break;
      case Event::value: break;
    }
    return true;  // keep everything; rejection is by exception
  };
  try {
    return Json::parse(text.data(), text.data() + text.size(), check, /*allow_exceptions=*/true,
                       /*ignore_comments=*/false);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte counts from 1 (n + 1 at the end of an n-byte text); report the 0-based offset.
    const std::size_t at = e.byte > 0 ? e.byte - 1 : 0;
    json_fail(file, nlohmann_problem(e) + " at byte " + std::to_string(at));
  } catch (const nlohmann::json::exception& e) {
    json_fail(file, nlohmann_problem(e));  // e.g. out_of_range.406: a number overflowing a double
  }
}

const Json* find(const Json& obj, const std::string& key) {
  if (!obj.is_object()) return nullptr;
  const auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

std::string shape_str(const std::vector<int>& s) {
  std::string out = "[";
  for (std::size_t i = 0; i < s.size(); ++i) out += (i ? "," : "") + std::to_string(s[i]);
  return out + "]";
}

}  // namespace

namespace detail {
class ModelLoader {
 public:
  ModelLoader(const std::string& file, Model& m) : file_(file), m_(m) {}

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw Error(file_, field, problem);
  }

  const Json& member(const Json& obj, const std::string& key, const std::string& where) const {
    const Json* v = find(obj, key);
    if (!v) fail(where + "." + key, "missing");
    return *v;
  }
  void only_keys(const Json& obj, std::initializer_list<const char*> keys, const std::string& where) const {
    for (const auto& item : obj.items()) {
      bool ok = false;
      for (const char* allowed : keys) ok = ok || item.key() == allowed;
      if (!ok) fail(where + "." + item.key(), "unknown key (this runtime does not understand it)");
    }
  }
  const std::string& str(const Json& v, const std::string& where) const {
    if (!v.is_string() || v.get_ref<const std::string&>().empty()) fail(where, "expected a non-empty string");
    return v.get_ref<const std::string&>();
  }
  // Accepts JSON integers and, as before, floats with an integral value ("2.0"), in [lo, hi].
  // Callers keep hi within int.
  int integer(const Json& v, const std::string& where, std::int64_t lo, std::int64_t hi) const {
    bool ok = false;
    std::int64_t n = 0;
    if (v.is_number_unsigned()) {
      const auto u = v.get<std::uint64_t>();
      ok = u <= static_cast<std::uint64_t>(hi);
      n = ok ? static_cast<std::int64_t>(u) : 0;
    } else if (v.is_number_integer()) {
      n = v.get<std::int64_t>();
      ok = n <= hi;
    } else if (v.is_number_float()) {
      const double d = v.get<double>();
      ok = d == std::floor(d) && d >= static_cast<double>(lo) && d <= static_cast<double>(hi);
      n = ok ? static_cast<std::int64_t>(d) : 0;
    }
    if (!ok || n < lo || n > hi)
      fail(where, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return static_cast<int>(n);
  }
  const Json& array(const Json& v, const std::string& where) const {
    if (!v.is_array()) fail(where, "expected an array");
    if (v.size() > kMaxItems) fail(where, "too many entries");
    return v;
  }
  std::vector<int> shape(const Json& v, const std::string& where, std::size_t min_rank, std::size_t max_rank) const {
    const auto& a = array(v, where);
    if (a.size() < min_rank || a.size() > max_rank)
      fail(where, "expected " + std::to_string(min_rank) + ".." + std::to_string(max_rank) + " dimensions");
    std::vector<int> s;
    std::int64_t n = 1;
    for (std::size_t i = 0; i < a.size(); ++i) {
      s.push_back(integer(a[i], where + "[" + std::to_string(i) + "]", 1, kMaxElements));
      n *= s.back();
      if (n > kMaxElements) fail(where, "too many elements");
    }
    return s;
  }
  static int numel(const std::vector<int>& s) {
    int n = 1;
    for (int d : s) n *= d;
    return n;
  }

  // --- values -----------------------------------------------------------------------------
  int define_value(const std::string& name, std::vector<int> shape, const std::string& where) {
    if (value_index_.count(name)) fail(where, "value '" + name + "' defined twice");
    if (m_.values_.size() >= kMaxItems) fail(where, "too many values");
    NnValue v;
    v.name = name;
    v.size = numel(shape);
    total_elements_ += v.size;
    if (total_elements_ > kMaxTotalElements) fail(where, "the graph's values need more than 2^26 floats per agent");
    v.shape = std::move(shape);
    m_.values_.push_back(std::move(v));
    const int idx = static_cast<int>(m_.values_.size()) - 1;
    value_index_[name] = idx;
    return idx;
  }
  int use_value(const Json& v, const std::string& where) const {
    const std::string& name = str(v, where);
    auto it = value_index_.find(name);
    if (it == value_index_.end()) fail(where, "value '" + name + "' is not defined before use");
    return it->second;
  }
  const NnValue& value(int idx) const { return m_.values_[static_cast<std::size_t>(idx)]; }

  // --- tensors ------------------------------------------------------------------------------
  void read_tensors(const Json& list, const std::string& data) {
    const auto& a = array(list, "tensors");
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string where = "tensors[" + std::to_string(i) + "]";
      const Json& t = a[i];
      if (!t.is_object()) fail(where, "expected an object");
      only_keys(t, {"name", "shape", "offset"}, where);
      NnTensor tensor;
      tensor.name = str(member(t, "name", where), where + ".name");
      const std::string twhere = "tensors[" + tensor.name + "]";
      if (tensor_index_.count(tensor.name)) fail(twhere, "duplicate tensor name");
      tensor.shape = shape(member(t, "shape", where), twhere + ".shape", 1, 4);
      const std::int64_t offset = integer(member(t, "offset", where), twhere + ".offset", 0, kWdtmMaxSectionBytes);
      if (offset % 4 != 0) fail(twhere + ".offset", "not a multiple of 4");
      const std::int64_t n = numel(tensor.shape);
      if (offset + 4 * n > static_cast<std::int64_t>(data.size()))
        fail(twhere, "shape " + shape_str(tensor.shape) + " at offset " + std::to_string(offset) +
                         " runs past the data section (" + std::to_string(data.size()) + " bytes)");
      tensor.data.resize(static_cast<std::size_t>(n));
      std::memcpy(tensor.data.data(), data.data() + offset, static_cast<std::size_t>(n) * 4);
      for (std::int64_t k = 0; k < n; ++k)
        if (!std::isfinite(tensor.data[static_cast<std::size_t>(k)]))
          fail(twhere, "non-finite weight (NaN or inf) at element " + std::to_string(k));
      tensor_index_[tensor.name] = static_cast<int>(m_.tensors_.size());
      m_.tensors_.push_back(std::move(tensor));
    }
    used_.assign(m_.tensors_.size(), false);
  }
  // Looks up a tensor by the name in v and checks its shape.
  int tensor_ref(const Json& v, const std::string& where, const std::vector<int>& want) {
    const std::string& name = str(v, where);
    auto it = tensor_index_.find(name);
    if (it == tensor_index_.end()) fail(where, "tensor '" + name + "' not found in tensors");
    const NnTensor& t = m_.tensors_[static_cast<std::size_t>(it->second)];
    if (t.shape != want)
      fail(where, "shape mismatch: tensor '" + name + "' is " + shape_str(t.shape) + ", the op needs " +
                      shape_str(want));
    used_[static_cast<std::size_t>(it->second)] = true;
    return it->second;
  }

  // --- sections -----------------------------------------------------------------------------
  void read_inputs(const Json& list) {
    const auto& a = array(list, "inputs");
    if (a.empty()) fail("inputs", "a model needs at least one input group");
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string where = "inputs[" + std::to_string(i) + "]";
      const Json& g = a[i];
      if (!g.is_object()) fail(where, "expected an object");
      only_keys(g, {"name", "shape", "offset", "scale"}, where);
      NnInput in;
      in.name = str(member(g, "name", where), where + ".name");
      in.shape = shape(member(g, "shape", where), where + ".shape", 1, 3);
      if (in.shape.size() == 2) fail(where + ".shape", "input groups are [n] vectors or [C,H,W] maps");
      in.size = numel(in.shape);
      const Json* off = find(g, "offset");
      const Json* sc = find(g, "scale");
      if ((off == nullptr) != (sc == nullptr)) fail(where, "normalisation needs both offset and scale");
      if (off) {
        in.offset = m_.tensors_[static_cast<std::size_t>(tensor_ref(*off, where + ".offset", {in.size}))].data;
        in.scale = m_.tensors_[static_cast<std::size_t>(tensor_ref(*sc, where + ".scale", {in.size}))].data;
      }
      in.value = define_value(in.name, in.shape, where + ".name");
      m_.inputs_.push_back(std::move(in));
    }
  }
  void read_states(const Json* list, std::vector<std::string>& updates) {
    if (!list) return;
    const auto& a = array(*list, "states");
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string where = "states[" + std::to_string(i) + "]";
      const Json& g = a[i];
      if (!g.is_object()) fail(where, "expected an object");
      only_keys(g, {"name", "size", "update"}, where);
      NnState st;
      st.name = str(member(g, "name", where), where + ".name");
      st.size = integer(member(g, "size", where), where + ".size", 1, kMaxElements);
      updates.push_back(str(member(g, "update", where), where + ".update"));
      st.value = define_value(st.name, {st.size}, where + ".name");
      m_.states_.push_back(std::move(st));
    }
  }

  void read_op(const Json& o, std::size_t i) {
    const std::string where = "ops[" + std::to_string(i) + "]";
    if (!o.is_object()) fail(where, "expected an object");
    const std::string& kind = str(member(o, "op", where), where + ".op");
    NnOpSpec op;
    static const std::pair<const char*, NnOp> kOps[] = {
        {"Linear", NnOp::Linear}, {"ReLU", NnOp::ReLU},       {"Tanh", NnOp::Tanh},
        {"ELU", NnOp::ELU},       {"Sigmoid", NnOp::Sigmoid}, {"Softmax", NnOp::Softmax},
        {"Concat", NnOp::Concat}, {"GRUCell", NnOp::GRUCell}, {"Conv2d", NnOp::Conv2d},
        {"Flatten", NnOp::Flatten}};
    bool known = false;
    for (const auto& [n, k] : kOps)
      if (kind == n) {
        op.op = k;
        known = true;
      }
    if (!known) fail(where + ".op", "unknown op '" + kind + "'");
    const std::string w = where + " (" + kind + ")";
    const auto& ins = array(member(o, "inputs", where), w + ".inputs");
    const auto& outs = array(member(o, "outputs", where), w + ".outputs");
    if (outs.size() != 1) fail(w + ".outputs", "expected exactly one output");
    for (std::size_t k = 0; k < ins.size(); ++k)
      op.inputs.push_back(use_value(ins[k], w + ".inputs[" + std::to_string(k) + "]"));
    auto need_inputs = [&](std::size_t n) {
      if (ins.size() != n) fail(w + ".inputs", "expected " + std::to_string(n) + " input(s), got " + std::to_string(ins.size()));
    };
    auto vector_input = [&](std::size_t k) -> int {
      const NnValue& v = value(op.inputs[k]);
      if (v.shape.size() != 1)
        fail(w + ".inputs[" + std::to_string(k) + "]", "value '" + v.name + "' has shape " + shape_str(v.shape) +
                                                          ", a vector is needed (use Flatten)");
      return v.size;
    };
    std::vector<int> out_shape;
    switch (op.op) {
      case NnOp::Linear: {
        only_keys(o, {"op", "name", "inputs", "outputs", "weight", "bias"}, where);
        need_inputs(1);
        const int in = vector_input(0);
        const Json& wj = member(o, "weight", where);
        const std::string& wname = str(wj, w + ".weight");
        auto it = tensor_index_.find(wname);
        if (it == tensor_index_.end()) fail(w + ".weight", "tensor '" + wname + "' not found in tensors");
        const auto& ws = m_.tensors_[static_cast<std::size_t>(it->second)].shape;
        if (ws.size() != 2 || ws[1] != in)
          fail(w + ".weight", "shape mismatch: tensor '" + wname + "' is " + shape_str(ws) +
                                  ", the op needs [out," + std::to_string(in) + "]");
        const int out = ws[0];
        op.weight = tensor_ref(wj, w + ".weight", {out, in});
        if (const Json* b = find(o, "bias"); b && !b->is_null()) op.bias = tensor_ref(*b, w + ".bias", {out});
        out_shape = {out};
        break;
      }
      case NnOp::ReLU:
      case NnOp::Tanh:
      case NnOp::Sigmoid:
        only_keys(o, {"op", "name", "inputs", "outputs"}, where);
        need_inputs(1);
        out_shape = value(op.inputs[0]).shape;
        break;
      case NnOp::ELU: {
        only_keys(o, {"op", "name", "inputs", "outputs", "alpha"}, where);
        need_inputs(1);
        if (const Json* a = find(o, "alpha")) {
          if (!a->is_number() || !(std::fabs(a->get<double>()) < 1e30)) fail(w + ".alpha", "expected a finite number");
          op.alpha = static_cast<float>(a->get<double>());
        }
        out_shape = value(op.inputs[0]).shape;
        break;
      }
      case NnOp::Softmax:
        only_keys(o, {"op", "name", "inputs", "outputs"}, where);
        need_inputs(1);
        out_shape = {vector_input(0)};
        break;
      case NnOp::Concat: {
        only_keys(o, {"op", "name", "inputs", "outputs"}, where);
        if (ins.empty()) fail(w + ".inputs", "expected at least one input");
        std::int64_t n = 0;
        for (std::size_t k = 0; k < ins.size(); ++k) n += vector_input(k);
        if (n > kMaxElements) fail(w, "output too large");
        out_shape = {static_cast<int>(n)};
        break;
      }
      case NnOp::Flatten:
        only_keys(o, {"op", "name", "inputs", "outputs"}, where);
        need_inputs(1);
        out_shape = {value(op.inputs[0]).size};
        break;
      case NnOp::GRUCell: {
        only_keys(o, {"op", "name", "inputs", "outputs", "weight_ih", "weight_hh", "bias_ih", "bias_hh"}, where);
        need_inputs(2);
        const int in = vector_input(0);
        const int h = vector_input(1);
        if (static_cast<std::int64_t>(h) * 3 > kMaxElements) fail(w, "hidden size too large");
        op.weight = tensor_ref(member(o, "weight_ih", where), w + ".weight_ih", {3 * h, in});
        op.weight_hh = tensor_ref(member(o, "weight_hh", where), w + ".weight_hh", {3 * h, h});
        const Json* bi = find(o, "bias_ih");
        const Json* bh = find(o, "bias_hh");
        if ((bi && !bi->is_null()) != (bh && !bh->is_null())) fail(w, "bias_ih and bias_hh go together");
        if (bi && !bi->is_null()) {
          op.bias = tensor_ref(*bi, w + ".bias_ih", {3 * h});
          op.bias_hh = tensor_ref(*bh, w + ".bias_hh", {3 * h});
        }
        out_shape = {h};
        break;
      }
      case NnOp::Conv2d: {
        only_keys(o, {"op", "name", "inputs", "outputs", "weight", "bias", "stride", "padding"}, where);
        need_inputs(1);
        const NnValue& x = value(op.inputs[0]);
        if (x.shape.size() != 3)
          fail(w + ".inputs[0]", "value '" + x.name + "' has shape " + shape_str(x.shape) + ", Conv2d needs [C,H,W]");
        const Json& wj = member(o, "weight", where);
        const std::string& wname = str(wj, w + ".weight");
        auto it = tensor_index_.find(wname);
        if (it == tensor_index_.end()) fail(w + ".weight", "tensor '" + wname + "' not found in tensors");
        const auto& ws = m_.tensors_[static_cast<std::size_t>(it->second)].shape;
        if (ws.size() != 4 || ws[1] != x.shape[0])
          fail(w + ".weight", "shape mismatch: tensor '" + wname + "' is " + shape_str(ws) + ", the op needs [out," +
                                  std::to_string(x.shape[0]) + ",kh,kw]");
        op.weight = tensor_ref(wj, w + ".weight", ws);
        if (const Json* b = find(o, "bias"); b && !b->is_null()) op.bias = tensor_ref(*b, w + ".bias", {ws[0]});
        auto pair = [&](const char* key, int* dst, int lo) {
          const Json* p = find(o, key);
          if (!p) return;
          const auto& a = array(*p, w + "." + key);
          if (a.size() != 2) fail(w + "." + key, "expected [h, w]");
          for (int k = 0; k < 2; ++k) dst[k] = integer(a[static_cast<std::size_t>(k)], w + "." + key, lo, 1 << 16);
        };
        pair("stride", op.stride, 1);
        pair("padding", op.padding, 0);
        const std::int64_t oh = (static_cast<std::int64_t>(x.shape[1]) + 2 * op.padding[0] - ws[2]) / op.stride[0] + 1;
        const std::int64_t ow = (static_cast<std::int64_t>(x.shape[2]) + 2 * op.padding[1] - ws[3]) / op.stride[1] + 1;
        if (x.shape[1] + 2 * op.padding[0] < ws[2] || x.shape[2] + 2 * op.padding[1] < ws[3])
          fail(w, "kernel larger than the padded input");
        if (static_cast<std::int64_t>(ws[0]) * oh * ow > kMaxElements ||
            static_cast<std::int64_t>(ws[1]) * ws[2] * ws[3] * oh * ow > kMaxElements)
          fail(w, "output too large");
        out_shape = {ws[0], static_cast<int>(oh), static_cast<int>(ow)};
        break;
      }
    }
    op.output = define_value(str(outs[0], w + ".outputs[0]"), out_shape, w + ".outputs[0]");
    m_.ops_.push_back(std::move(op));
  }

  void load(std::string_view bytes) {
    m_.source_ = file_;
    WdtmContainer c = parse_wdtm_container(bytes, file_);
    const Json root = parse_manifest(c.manifest, file_);
    if (!root.is_object()) fail("manifest", "expected a JSON object");
    only_keys(root, {"format", "inputs", "states", "ops", "outputs", "tensors", "metadata"}, "manifest");
    if (const Json* f = find(root, "format"); !f || !f->is_string() || f->get_ref<const std::string&>() != "wdtm")
      fail("manifest.format", "expected \"wdtm\"");
    read_tensors(member(root, "tensors", "manifest"), c.data);
    read_inputs(member(root, "inputs", "manifest"));
    std::vector<std::string> updates;
    read_states(find(root, "states"), updates);
    const auto& ops = array(member(root, "ops", "manifest"), "ops");
    for (std::size_t i = 0; i < ops.size(); ++i) read_op(ops[i], i);
    for (std::size_t s = 0; s < updates.size(); ++s) {
      const std::string where = "states[" + std::to_string(s) + "].update";
      auto it = value_index_.find(updates[s]);
      if (it == value_index_.end()) fail(where, "value '" + updates[s] + "' is not defined");
      const NnValue& v = value(it->second);
      if (v.shape.size() != 1 || v.size != m_.states_[s].size)
        fail(where, "value '" + v.name + "' has shape " + shape_str(v.shape) + ", the state has size " +
                        std::to_string(m_.states_[s].size));
      m_.states_[s].update = it->second;
    }
    const auto& outs = array(member(root, "outputs", "manifest"), "outputs");
    if (outs.empty()) fail("outputs", "a model needs at least one output");
    std::set<std::string> seen;
    for (std::size_t i = 0; i < outs.size(); ++i) {
      const std::string where = "outputs[" + std::to_string(i) + "]";
      NnOutput out;
      out.value = use_value(outs[i], where);
      out.name = value(out.value).name;
      out.size = value(out.value).size;
      if (!seen.insert(out.name).second) fail(where, "output '" + out.name + "' listed twice");
      m_.outputs_.push_back(std::move(out));
    }
    for (std::size_t t = 0; t < used_.size(); ++t)
      if (!used_[t]) fail("tensors[" + m_.tensors_[t].name + "]", "not used by any op or input");
    if (const Json* meta = find(root, "metadata")) {
      if (!meta->is_object()) fail("manifest.metadata", "expected a JSON object");
      // Compact, keys sorted. The parser already rejected invalid UTF-8, so dump() cannot throw
      // type_error.316; load_model_from_bytes still converts any nlohmann exception.
      m_.metadata_json_ = meta->dump();
    }
  }

 private:
  const std::string& file_;
  Model& m_;
  std::map<std::string, int> value_index_;
  std::map<std::string, int> tensor_index_;
  std::vector<bool> used_;
  std::int64_t total_elements_ = 0;
};
}  // namespace detail

int Model::input_index(std::string_view name) const {
  for (std::size_t i = 0; i < inputs_.size(); ++i)
    if (inputs_[i].name == name) return static_cast<int>(i);
  return -1;
}
int Model::output_index(std::string_view name) const {
  for (std::size_t i = 0; i < outputs_.size(); ++i)
    if (outputs_[i].name == name) return static_cast<int>(i);
  return -1;
}
int Model::state_index(std::string_view name) const {
  for (std::size_t i = 0; i < states_.size(); ++i)
    if (states_[i].name == name) return static_cast<int>(i);
  return -1;
}
const NnTensor* Model::tensor(std::string_view name) const {
  for (const auto& t : tensors_)
    if (t.name == name) return &t;
  return nullptr;
}

std::shared_ptr<const Model> load_model_from_bytes(std::string_view bytes, const std::string& source) {
  auto m = std::make_shared<Model>();
  try {
    detail::ModelLoader(source, *m).load(bytes);
  } catch (const nlohmann::json::exception& e) {
    // Not expected (every access is type-checked first), but the contract is that only
    // wdt::Error leaves the loader.
    throw Error(source, "manifest", nlohmann_problem(e));
  }
  return m;
}

std::shared_ptr<const Model> load_model(const std::filesystem::path& path) {
  const std::string bytes = read_file(path);
  return load_model_from_bytes(bytes, path.string());
}

}  // namespace wdt
