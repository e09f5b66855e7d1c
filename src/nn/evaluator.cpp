// Evaluation of a validated Model with Eigen, float32. Every value is a column-major
// [size x batch] matrix, which is exactly the caller's agent-major [batch, size] memory, so
// batched Linear layers become one GEMM (one GEMV at batch 1) with no transposes.
#include <Eigen/Core>
#include <cassert>
#include <cstring>

#include "wdt/core/error.hpp"
#include "wdt/nn/model.hpp"

namespace wdt {
namespace {

using Mat = Eigen::Map<Eigen::MatrixXf>;
using CMat = Eigen::Map<const Eigen::MatrixXf>;
using RowMat = Eigen::Map<Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;
using CRowMat = Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;
using CVec = Eigen::Map<const Eigen::VectorXf>;
using Arr = Eigen::Map<Eigen::ArrayXXf>;
using CArr = Eigen::Map<const Eigen::ArrayXXf>;

const NnTensor& tensor_at(const Model& m, int i) { return m.tensors()[static_cast<std::size_t>(i)]; }

std::size_t scratch_floats(const Model& m, const detail::NnOpSpec& op) {
  const auto& vals = m.values();
  if (op.op == NnOp::GRUCell) return 6 * static_cast<std::size_t>(vals[static_cast<std::size_t>(op.output)].size);
  if (op.op == NnOp::Conv2d) {
    const auto& ws = tensor_at(m, op.weight).shape;
    const auto& out = vals[static_cast<std::size_t>(op.output)].shape;
    return static_cast<std::size_t>(ws[1]) * ws[2] * ws[3] * out[1] * out[2];
  }
  return 0;
}

}  // namespace

ModelState::ModelState(const Model& model, int batch) : batch_(batch) {
  assert(batch >= 1);
  for (const auto& s : model.states()) {
    sizes_.push_back(s.size);
    slots_.emplace_back(static_cast<std::size_t>(s.size) * static_cast<std::size_t>(batch), 0.0f);
  }
}

void ModelState::reset() {
  for (auto& s : slots_) std::fill(s.begin(), s.end(), 0.0f);
}

void ModelState::reset(int agent) {
  assert(agent >= 0 && agent < batch_);
  for (std::size_t s = 0; s < slots_.size(); ++s) {
    const auto n = static_cast<std::size_t>(sizes_[s]);
    std::fill_n(slots_[s].begin() + static_cast<std::ptrdiff_t>(n * static_cast<std::size_t>(agent)), n, 0.0f);
  }
}

Evaluator::Evaluator(std::shared_ptr<const Model> model, int max_batch)
    : model_(std::move(model)), max_batch_(max_batch) {
  assert(model_ && max_batch >= 1);
  for (const auto& v : model_->values())
    values_.emplace_back(static_cast<std::size_t>(v.size) * static_cast<std::size_t>(max_batch), 0.0f);
  for (const auto& op : model_->ops()) {
    // GRU gates scale with the batch; the conv im2col buffer is reused agent by agent.
    std::size_t n = scratch_floats(*model_, op);
    if (op.op == NnOp::GRUCell) n *= static_cast<std::size_t>(max_batch);
    scratch_.emplace_back(n, 0.0f);
  }
}

void Evaluator::step(std::span<const float* const> inputs, ModelState& state, std::span<float* const> outputs) {
  const Model& m = *model_;
  const int batch = state.batch();
  assert(batch <= max_batch_);
  assert(inputs.size() == m.inputs().size());
  assert(outputs.size() == m.outputs().size());
  assert(static_cast<std::size_t>(state.num_slots()) == m.states().size());
  const auto& vals = m.values();
  auto buf = [&](int v) { return values_[static_cast<std::size_t>(v)].data(); };
  auto size_of = [&](int v) { return vals[static_cast<std::size_t>(v)].size; };
  auto floats = [&](int v) { return static_cast<std::size_t>(size_of(v)) * static_cast<std::size_t>(batch); };

  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const NnInput& in = m.inputs()[i];
    if (in.offset.empty()) {
      std::memcpy(buf(in.value), inputs[i], floats(in.value) * sizeof(float));
    } else {
      CArr src(inputs[i], in.size, batch);
      Arr dst(buf(in.value), in.size, batch);
      const Eigen::Map<const Eigen::ArrayXf> off(in.offset.data(), in.size);
      const Eigen::Map<const Eigen::ArrayXf> sc(in.scale.data(), in.size);
      dst = (src.colwise() - off).colwise() * sc;
    }
  }
  for (std::size_t s = 0; s < m.states().size(); ++s) {
    const NnState& st = m.states()[s];
    std::memcpy(buf(st.value), state.slot(static_cast<int>(s)), floats(st.value) * sizeof(float));
  }

  for (std::size_t k = 0; k < m.ops().size(); ++k) {
    const detail::NnOpSpec& op = m.ops()[k];
    const int out_n = size_of(op.output);
    float* out = buf(op.output);
    switch (op.op) {
      case NnOp::Linear: {
        const NnTensor& w = tensor_at(m, op.weight);
        const int in_n = size_of(op.inputs[0]);
        Mat y(out, out_n, batch);
        y.noalias() = CRowMat(w.data.data(), out_n, in_n) * CMat(buf(op.inputs[0]), in_n, batch);
        if (op.bias >= 0) y.colwise() += CVec(tensor_at(m, op.bias).data.data(), out_n);
        break;
      }
      case NnOp::ReLU: {
        Arr(out, out_n, batch) = CArr(buf(op.inputs[0]), out_n, batch).max(0.0f);
        break;
      }
      case NnOp::Tanh: {
        Arr(out, out_n, batch) = CArr(buf(op.inputs[0]), out_n, batch).tanh();
        break;
      }
      case NnOp::Sigmoid: {
        CArr x(buf(op.inputs[0]), out_n, batch);
        Arr(out, out_n, batch) = ((-x).exp() + 1.0f).inverse();
        break;
      }
      case NnOp::ELU: {
        CArr x(buf(op.inputs[0]), out_n, batch);
        Arr(out, out_n, batch) = (x > 0.0f).select(x, op.alpha * x.min(0.0f).expm1());
        break;
      }
      case NnOp::Softmax: {
        CArr x(buf(op.inputs[0]), out_n, batch);
        Arr y(out, out_n, batch);
        for (int b = 0; b < batch; ++b) {
          // Subtract the max so exp never overflows, as torch.softmax does.
          y.col(b) = (x.col(b) - x.col(b).maxCoeff()).exp();
          y.col(b) /= y.col(b).sum();
        }
        break;
      }
      case NnOp::Flatten: {
        std::memcpy(out, buf(op.inputs[0]), floats(op.output) * sizeof(float));
        break;
      }
      case NnOp::Concat: {
        // Agent-major: each agent's pieces go side by side.
        for (int b = 0; b < batch; ++b) {
          float* dst = out + static_cast<std::ptrdiff_t>(b) * out_n;
          for (int v : op.inputs) {
            const int n = size_of(v);
            std::memcpy(dst, buf(v) + static_cast<std::ptrdiff_t>(b) * n, static_cast<std::size_t>(n) * sizeof(float));
            dst += n;
          }
        }
        break;
      }
      case NnOp::GRUCell: {
        const int h = out_n;
        const int in_n = size_of(op.inputs[0]);
        float* sc = scratch_[k].data();
        Mat gi(sc, 3 * h, batch);
        Mat gh(sc + static_cast<std::ptrdiff_t>(3) * h * max_batch_, 3 * h, batch);
        CMat x(buf(op.inputs[0]), in_n, batch);
        CMat hprev(buf(op.inputs[1]), h, batch);
        gi.noalias() = CRowMat(tensor_at(m, op.weight).data.data(), 3 * h, in_n) * x;
        gh.noalias() = CRowMat(tensor_at(m, op.weight_hh).data.data(), 3 * h, h) * hprev;
        if (op.bias >= 0) {
          gi.colwise() += CVec(tensor_at(m, op.bias).data.data(), 3 * h);
          gh.colwise() += CVec(tensor_at(m, op.bias_hh).data.data(), 3 * h);
        }
        // PyTorch gate order r, z, n: r and z are sigmoids of (W_i x + b_i + W_h h + b_h).
        auto rz = (gi.topRows(2 * h).array() + gh.topRows(2 * h).array());
        gi.topRows(2 * h).array() = ((-rz).exp() + 1.0f).inverse();
        auto r = gi.topRows(h).array();
        auto z = gi.middleRows(h, h).array();
        auto n = gi.bottomRows(h).array();
        n = (n + r * gh.bottomRows(h).array()).tanh();
        Mat(out, h, batch).array() = n + z * (hprev.array() - n);
        break;
      }
      case NnOp::Conv2d: {
        const NnTensor& w = tensor_at(m, op.weight);
        const int c_in = w.shape[1], kh = w.shape[2], kw = w.shape[3];
        const auto& xs = vals[static_cast<std::size_t>(op.inputs[0])].shape;
        const auto& ys = vals[static_cast<std::size_t>(op.output)].shape;
        const int ih = xs[1], iw = xs[2], oh = ys[1], ow = ys[2];
        const int kdim = c_in * kh * kw, pix = oh * ow;
        const int in_n = size_of(op.inputs[0]);
        float* col = scratch_[k].data();
        CRowMat wm(w.data.data(), ys[0], kdim);
        for (int b = 0; b < batch; ++b) {
          const float* x = buf(op.inputs[0]) + static_cast<std::ptrdiff_t>(b) * in_n;
          // im2col: row (c, i, j) of the kernel, column (oy, ox) of the output.
          float* dst = col;
          for (int c = 0; c < c_in; ++c)
            for (int i = 0; i < kh; ++i)
              for (int j = 0; j < kw; ++j)
                for (int oy = 0; oy < oh; ++oy) {
                  const int y = oy * op.stride[0] + i - op.padding[0];
                  const bool row_in = y >= 0 && y < ih;
                  for (int ox = 0; ox < ow; ++ox) {
                    const int xx = ox * op.stride[1] + j - op.padding[1];
                    *dst++ = (row_in && xx >= 0 && xx < iw) ? x[(c * ih + y) * iw + xx] : 0.0f;
                  }
                }
          RowMat y(out + static_cast<std::ptrdiff_t>(b) * out_n, ys[0], pix);
          y.noalias() = wm * CRowMat(col, kdim, pix);
          if (op.bias >= 0) y.colwise() += CVec(tensor_at(m, op.bias).data.data(), ys[0]);
        }
        break;
      }
    }
  }

  for (std::size_t s = 0; s < m.states().size(); ++s) {
    const NnState& st = m.states()[s];
    std::memcpy(state.slot(static_cast<int>(s)), buf(st.update), floats(st.update) * sizeof(float));
  }
  for (std::size_t o = 0; o < outputs.size(); ++o) {
    const NnOutput& out = m.outputs()[o];
    std::memcpy(outputs[o], buf(out.value), floats(out.value) * sizeof(float));
  }
}

std::map<std::string, std::vector<float>> Evaluator::forward(const std::map<std::string, std::vector<float>>& inputs,
                                                             ModelState& state) {
  const Model& m = *model_;
  const auto batch = static_cast<std::size_t>(state.batch());
  if (state.batch() > max_batch_)
    throw Error(m.source(), "forward", "batch " + std::to_string(batch) + " exceeds the evaluator's " +
                                           std::to_string(max_batch_));
  std::vector<const float*> in_ptrs;
  for (const auto& in : m.inputs()) {
    auto it = inputs.find(in.name);
    if (it == inputs.end()) throw Error(m.source(), "inputs." + in.name, "missing");
    if (it->second.size() != batch * static_cast<std::size_t>(in.size))
      throw Error(m.source(), "inputs." + in.name,
                  "expected " + std::to_string(batch * static_cast<std::size_t>(in.size)) + " floats, got " +
                      std::to_string(it->second.size()));
    in_ptrs.push_back(it->second.data());
  }
  for (const auto& [name, v] : inputs)
    if (m.input_index(name) < 0) throw Error(m.source(), "inputs." + name, "the model has no such input");
  std::map<std::string, std::vector<float>> result;
  std::vector<float*> out_ptrs;
  for (const auto& out : m.outputs()) {
    auto& v = result[out.name];
    v.resize(batch * static_cast<std::size_t>(out.size));
  }
  for (const auto& out : m.outputs()) out_ptrs.push_back(result[out.name].data());
  step(in_ptrs, state, out_ptrs);
  return result;
}

}  // namespace wdt
