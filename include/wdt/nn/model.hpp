#pragma once
/// The learned-model runtime (docs/wdtm_format.md): networks trained in PyTorch, exported by
/// tools/train_py/wdt_train/wdtm.py as `.wdtm` files (docs/wdtm_format.md), evaluated here in
/// float32 with Eigen. No LibTorch/ONNX.
///
/// Ownership and threads: a Model is immutable after load_model and may be shared by any number
/// of threads (hold it by std::shared_ptr<const Model>). Each thread owns an Evaluator (its
/// workspaces), and each group of agents a ModelState (recurrent hidden states), both mutable.
///
/// Memory layout of batched data: "agent-major", i.e. for a value of size n and batch B, agent
/// b's n floats are contiguous at [b*n, (b+1)*n) (PyTorch's [B, n] row-major). Map-shaped values
/// [C, H, W] are flattened in C, H, W order as PyTorch does.
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "wdt/nn/kernels.hpp"

namespace wdt {

/// The operations a `.wdtm` manifest may use (docs/wdtm_format.md lists their exact semantics).
enum class NnOp { Linear, ReLU, Tanh, ELU, Sigmoid, Softmax, Concat, GRUCell, Conv2d, Flatten };

/// Manifest spelling of an op ("Linear", "GRUCell", ...).
const char* nn_op_name(NnOp op);

/// A named float32 tensor in PyTorch layout (row-major, shape as torch reports it).
struct NnTensor {
  std::string name;          ///< manifest name, e.g. "encoder.0.weight"
  std::vector<int> shape;    ///< dimensions, outermost first
  std::vector<float> data;   ///< row-major values, product(shape) of them
};

/// A named per-agent value in the graph: an input group, a recurrent state or an op output.
struct NnValue {
  std::string name;        ///< unique within the model
  std::vector<int> shape;  ///< [n] for vectors, [C, H, W] for maps
  int size = 0;            ///< product(shape)
};

/// One observation group the model expects. Normalisation applied by the runtime before the
/// graph: x_model = (x_raw - offset) * scale, per feature (identity when absent).
struct NnInput {
  std::string name;            ///< group name, e.g. "wireless"
  int value = -1;              ///< index into Model::values()
  int size = 0;                ///< features per agent
  std::vector<int> shape;      ///< [n] or [C, H, W]
  std::vector<float> offset;   ///< size entries, or empty (no normalisation)
  std::vector<float> scale;    ///< size entries, or empty (no normalisation)
};

/// A recurrent state carried between steps (e.g. a GRU hidden state): read as value `value`
/// at the start of a step, replaced by value `update` at its end. Zero after a reset.
struct NnState {
  std::string name;  ///< state name (also the value name read by ops)
  int value = -1;    ///< index of the state value in Model::values()
  int update = -1;   ///< index of the value that becomes the next state
  int size = 0;      ///< floats per agent
};

/// A named model output (e.g. "actor", "critic").
struct NnOutput {
  std::string name;  ///< the value's name
  int value = -1;    ///< index into Model::values()
  int size = 0;      ///< floats per agent
};

namespace detail {
/// One compiled op: value and tensor indices resolved, shapes checked at load time.
struct NnOpSpec {
  NnOp op = NnOp::Linear;
  std::vector<int> inputs;  ///< value indices
  int output = -1;          ///< value index
  int weight = -1, bias = -1;        ///< tensor indices (Linear, Conv2d; GRUCell: weight_ih/bias_ih)
  int weight_hh = -1, bias_hh = -1;  ///< GRUCell only
  float alpha = 1.0f;                ///< ELU
  int stride[2] = {1, 1};            ///< Conv2d (h, w)
  int padding[2] = {0, 0};           ///< Conv2d (h, w)
};
class ModelLoader;  // src/nn/model.cpp
}  // namespace detail

/// An immutable, validated network. Create with load_model / load_model_from_bytes.
class Model {
 public:
  /// File name the model was loaded from (for messages).
  const std::string& source() const { return source_; }
  /// Observation groups in manifest order; Evaluator::step takes inputs in this order.
  const std::vector<NnInput>& inputs() const { return inputs_; }
  /// Recurrent states in manifest order; ModelState holds one slot per entry.
  const std::vector<NnState>& states() const { return states_; }
  /// Outputs in manifest order; Evaluator::step writes outputs in this order.
  const std::vector<NnOutput>& outputs() const { return outputs_; }
  /// All graph values (inputs, states, op outputs) in definition order.
  const std::vector<NnValue>& values() const { return values_; }
  /// Weights, in manifest order.
  const std::vector<NnTensor>& tensors() const { return tensors_; }
  /// Ops in execution order.
  const std::vector<detail::NnOpSpec>& ops() const { return ops_; }
  /// Free-form metadata (training config, git revision), compact JSON text; "{}" when none.
  const std::string& metadata_json() const { return metadata_json_; }
  /// Index of the named input / output / state, or -1.
  int input_index(std::string_view name) const;
  int output_index(std::string_view name) const;
  int state_index(std::string_view name) const;
  /// The named tensor, or nullptr.
  const NnTensor* tensor(std::string_view name) const;

 private:
  friend class detail::ModelLoader;
  std::string source_;
  std::vector<NnInput> inputs_;
  std::vector<NnState> states_;
  std::vector<NnOutput> outputs_;
  std::vector<NnValue> values_;
  std::vector<NnTensor> tensors_;
  std::vector<detail::NnOpSpec> ops_;
  std::string metadata_json_ = "{}";
};

/// Reads and fully validates a `.wdtm` file. Throws wdt::Error "<file>: <field>: <problem>" for
/// a missing, truncated or corrupt file, bad magic, unknown version, bad checksum, bad JSON,
/// unknown op or key, shape mismatch between manifest and tensors, NaN/inf weights, or a graph
/// that uses a value before defining it.
std::shared_ptr<const Model> load_model(const std::filesystem::path& path);

/// Same as load_model, from file bytes in memory; `source` names them in messages.
std::shared_ptr<const Model> load_model_from_bytes(std::string_view bytes, const std::string& source);

/// Recurrent hidden states of `batch` agents, zero-initialised. Owned by the caller (one per
/// group of agents); reset an agent's slots when its episode starts.
class ModelState {
 public:
  /// State for `batch` >= 1 agents of `model` (model is read for sizes only, not retained).
  ModelState(const Model& model, int batch);
  /// Number of agents.
  int batch() const { return batch_; }
  /// Number of state slots (Model::states().size()).
  int num_slots() const { return static_cast<int>(slots_.size()); }
  /// Floats per agent in slot s.
  int slot_size(int s) const { return sizes_[static_cast<std::size_t>(s)]; }
  /// Slot s, agent-major [batch x slot_size(s)].
  float* slot(int s) { return slots_[static_cast<std::size_t>(s)].data(); }
  const float* slot(int s) const { return slots_[static_cast<std::size_t>(s)].data(); }
  /// Zeroes every agent's states.
  void reset();
  /// Zeroes agent `agent`'s states (0 <= agent < batch()).
  void reset(int agent);

 private:
  int batch_;
  std::vector<int> sizes_;
  std::vector<std::vector<float>> slots_;
};

/// Per-thread evaluation workspace for one model, sized once for up to `max_batch` agents.
/// step() allocates no memory. Not thread-safe; use one Evaluator per thread.
class Evaluator {
 public:
  /// Preallocates workspaces for batches of 1..max_batch agents; the numeric work runs in the
  /// process-wide kernels (default_nn_kernels: the best ISA the CPU has, or WDT_NN_ISA's).
  explicit Evaluator(std::shared_ptr<const Model> model, int max_batch = 1);
  /// The same with the given kernels (e.g. one ISA level after another in a test).
  Evaluator(std::shared_ptr<const Model> model, int max_batch, const NnKernelSet& kernels);

  /// One step for state.batch() agents (<= max_batch). inputs[i]: agent-major raw (not
  /// normalised) data of model.inputs()[i]; outputs[o]: room for batch x model.outputs()[o].size
  /// floats. Updates state's slots in place. Spans must match the model's counts (asserted).
  void step(std::span<const float* const> inputs, ModelState& state, std::span<float* const> outputs);

  /// Convenience (allocates): named raw inputs (each batch x size, batch = state.batch()) ->
  /// named outputs. Throws wdt::Error for a missing, unknown or wrongly sized input.
  std::map<std::string, std::vector<float>> forward(const std::map<std::string, std::vector<float>>& inputs,
                                                    ModelState& state);

  /// The model evaluated.
  const Model& model() const { return *model_; }
  /// Largest batch step() accepts.
  int max_batch() const { return max_batch_; }
  /// The kernels step() runs in.
  const NnKernelSet& kernels() const { return kernels_; }

 private:
  std::shared_ptr<const Model> model_;
  int max_batch_;
  NnKernelSet kernels_;
  std::vector<std::vector<float>> values_;   // per value: max_batch x size
  std::vector<std::vector<float>> scratch_;  // per op: GRU gates / conv im2col
};

}  // namespace wdt
