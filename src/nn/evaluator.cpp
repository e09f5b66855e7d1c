// Evaluation of a validated Model, float32: the graph walk, with the numeric work in the kernels
// of the chosen ISA (src/nn/kernels.cpp). Every value is agent-major [batch, size] memory.
#include <cassert>
#include <cstring>

#include "nn/kernel_abi.hpp"
#include "wdt/core/error.hpp"
#include "wdt/nn/model.hpp"

namespace wdt {
namespace {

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
    : Evaluator(std::move(model), max_batch, default_nn_kernels()) {}

Evaluator::Evaluator(std::shared_ptr<const Model> model, int max_batch, const NnKernelSet& kernels)
    : model_(std::move(model)), max_batch_(max_batch), kernels_(kernels) {
  assert(model_ && max_batch >= 1 && kernels_.table);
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
  const WdtNnKernels& kern = *kernels_.table;
  const int batch = state.batch();
  assert(batch <= max_batch_);
  assert(inputs.size() == m.inputs().size());
  assert(outputs.size() == m.outputs().size());
  assert(static_cast<std::size_t>(state.num_slots()) == m.states().size());
  const auto& vals = m.values();
  auto buf = [&](int v) { return values_[static_cast<std::size_t>(v)].data(); };
  auto size_of = [&](int v) { return vals[static_cast<std::size_t>(v)].size; };
  auto floats = [&](int v) { return static_cast<std::size_t>(size_of(v)) * static_cast<std::size_t>(batch); };
  auto weights = [&](int t) { return t >= 0 ? tensor_at(m, t).data.data() : nullptr; };

  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const NnInput& in = m.inputs()[i];
    if (in.offset.empty())
      std::memcpy(buf(in.value), inputs[i], floats(in.value) * sizeof(float));
    else
      kern.normalise(inputs[i], in.offset.data(), in.scale.data(), buf(in.value), in.size, batch);
  }
  for (std::size_t s = 0; s < m.states().size(); ++s) {
    const NnState& st = m.states()[s];
    std::memcpy(buf(st.value), state.slot(static_cast<int>(s)), floats(st.value) * sizeof(float));
  }

  for (std::size_t k = 0; k < m.ops().size(); ++k) {
    const detail::NnOpSpec& op = m.ops()[k];
    const int out_n = size_of(op.output);
    const int count = out_n * batch;
    float* out = buf(op.output);
    switch (op.op) {
      case NnOp::Linear:
        kern.linear(weights(op.weight), weights(op.bias), buf(op.inputs[0]), out, out_n, size_of(op.inputs[0]), batch);
        break;
      case NnOp::ReLU: kern.relu(buf(op.inputs[0]), out, count); break;
      case NnOp::Tanh: kern.tanh(buf(op.inputs[0]), out, count); break;
      case NnOp::Sigmoid: kern.sigmoid(buf(op.inputs[0]), out, count); break;
      case NnOp::ELU: kern.elu(buf(op.inputs[0]), out, count, op.alpha); break;
      case NnOp::Softmax: kern.softmax(buf(op.inputs[0]), out, out_n, batch); break;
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
        float* sc = scratch_[k].data();
        kern.gru_cell(weights(op.weight), weights(op.bias), weights(op.weight_hh), weights(op.bias_hh),
                      buf(op.inputs[0]), buf(op.inputs[1]), out, sc,
                      sc + static_cast<std::ptrdiff_t>(3) * out_n * max_batch_, size_of(op.inputs[0]), out_n, batch);
        break;
      }
      case NnOp::Conv2d: {
        const NnTensor& w = tensor_at(m, op.weight);
        const auto& xs = vals[static_cast<std::size_t>(op.inputs[0])].shape;
        const auto& ys = vals[static_cast<std::size_t>(op.output)].shape;
        const WdtNnConvShape shape{w.shape[1], xs[1],         xs[2],         ys[0],         ys[1],        ys[2],
                                   w.shape[2], w.shape[3],    op.stride[0],  op.stride[1],  op.padding[0], op.padding[1]};
        kern.conv2d(w.data.data(), weights(op.bias), buf(op.inputs[0]), out, scratch_[k].data(), &shape, batch);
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
