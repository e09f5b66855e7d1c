#pragma once
// The C interface between the runtime and its numeric kernels (src/nn/kernels.cpp). The same
// source is compiled into the library (the x86-64-v2 baseline) and into one shared object per
// ISA level (wdt_nn_kernels_v2/v3/v4.so, src/nn/kernels.cmake), each exporting only the entry
// point below. Only plain C types cross it, so the objects' Eigen copies, built with different
// -march flags, never meet the library's (docs/wdtm_format.md "Kernels by ISA").
//
// Layout: every batched value is agent-major [batch x n] (column-major [n x batch] to Eigen).
// Weights are PyTorch's row-major [out x in]. A null bias means none.
#include <cstdint>

extern "C" {

/// Bumped whenever a field below changes meaning; the loader rejects other versions.
#define WDT_NN_KERNEL_ABI 1u
/// The one symbol a kernel object exports.
#define WDT_NN_KERNEL_ENTRY "wdt_nn_kernels"

/// Shapes of one Conv2d op (docs/wdtm_format.md).
struct WdtNnConvShape {
  int c_in, in_h, in_w;     // input [C, H, W]
  int c_out, out_h, out_w;  // output [O, Ho, Wo]
  int k_h, k_w;             // kernel
  int stride_h, stride_w, pad_h, pad_w;
};

struct WdtNnKernels {
  uint32_t abi;      // WDT_NN_KERNEL_ABI
  uint32_t size;     // sizeof(WdtNnKernels) as compiled into the object
  const char* isa;   // "v2", "v3" or "v4": the -march level the object was compiled for
  const char* simd;  // what Eigen vectorised the object for, e.g. "FMA AVX2 AVX SSE4.2"

  // dst = (src - offset) * scale, per feature.
  void (*normalise)(const float* src, const float* offset, const float* scale, float* dst, int n, int batch);
  // y [out_n x batch] = W [out_n x in_n] x [in_n x batch] + bias.
  void (*linear)(const float* w, const float* bias, const float* x, float* y, int out_n, int in_n, int batch);
  // Element-wise over count floats (y may not alias x).
  void (*relu)(const float* x, float* y, int count);
  void (*tanh)(const float* x, float* y, int count);
  void (*sigmoid)(const float* x, float* y, int count);
  void (*elu)(const float* x, float* y, int count, float alpha);
  // Per agent, over its n values.
  void (*softmax)(const float* x, float* y, int n, int batch);
  // torch.nn.GRUCell, gates r, z, n. Biases both or neither. gi, gh: 3h x batch floats of scratch.
  void (*gru_cell)(const float* w_ih, const float* b_ih, const float* w_hh, const float* b_hh, const float* x,
                   const float* h_prev, float* h_out, float* gi, float* gh, int in_n, int h, int batch);
  // torch.nn.Conv2d per agent (x: batch x C*H*W, y: batch x O*Ho*Wo); col: C*kh*kw*Ho*Wo floats.
  void (*conv2d)(const float* w, const float* bias, const float* x, float* y, float* col,
                 const WdtNnConvShape* s, int batch);
};

typedef const WdtNnKernels* (*WdtNnKernelsEntry)(void);

/// The baseline compiled into the library (src/nn/kernels.cpp without WDT_NN_KERNEL_OBJECT).
const WdtNnKernels* wdt_nn_builtin_kernels(void);
}
