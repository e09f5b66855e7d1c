// The runtime's numeric kernels (src/nn/kernel_abi.hpp), in Eigen, float32. Compiled twice over:
// into wdt_nn with the project's flags (the built-in baseline), and with WDT_NN_KERNEL_OBJECT into
// one shared object per ISA level, where Eigen picks its packet width (SSE, AVX2+FMA, AVX-512)
// from -march. Everything here has internal linkage or is hidden in the objects (the version
// script exports only the entry point), so no Eigen template is ever shared across them.
#include <Eigen/Core>

#include "nn/kernel_abi.hpp"

namespace {

using Mat = Eigen::Map<Eigen::MatrixXf>;
using CMat = Eigen::Map<const Eigen::MatrixXf>;
using RowMat = Eigen::Map<Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;
using CRowMat = Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;
using CVec = Eigen::Map<const Eigen::VectorXf>;
using Arr = Eigen::Map<Eigen::ArrayXXf>;
using CArr = Eigen::Map<const Eigen::ArrayXXf>;
using Vec1 = Eigen::Map<Eigen::ArrayXf>;
using CVec1 = Eigen::Map<const Eigen::ArrayXf>;

void normalise(const float* src, const float* offset, const float* scale, float* dst, int n, int batch) {
  Arr(dst, n, batch) = (CArr(src, n, batch).colwise() - CVec1(offset, n)).colwise() * CVec1(scale, n);
}

// Batch 1 is one GEMV, larger batches one GEMM, with no transposes: [n x batch] column-major is
// exactly the caller's agent-major memory.
void linear(const float* w, const float* bias, const float* x, float* y, int out_n, int in_n, int batch) {
  Mat out(y, out_n, batch);
  out.noalias() = CRowMat(w, out_n, in_n) * CMat(x, in_n, batch);
  if (bias) out.colwise() += CVec(bias, out_n);
}

void relu(const float* x, float* y, int count) { Vec1(y, count) = CVec1(x, count).max(0.0f); }

void tanh_op(const float* x, float* y, int count) { Vec1(y, count) = CVec1(x, count).tanh(); }

void sigmoid(const float* x, float* y, int count) {
  Vec1(y, count) = ((-CVec1(x, count)).exp() + 1.0f).inverse();
}

void elu(const float* x, float* y, int count, float alpha) {
  CVec1 v(x, count);
  Vec1(y, count) = (v > 0.0f).select(v, alpha * v.min(0.0f).expm1());
}

void softmax(const float* x, float* y, int n, int batch) {
  CArr in(x, n, batch);
  Arr out(y, n, batch);
  for (int b = 0; b < batch; ++b) {
    // Subtract the max so exp never overflows, as torch.softmax does.
    out.col(b) = (in.col(b) - in.col(b).maxCoeff()).exp();
    out.col(b) /= out.col(b).sum();
  }
}

void gru_cell(const float* w_ih, const float* b_ih, const float* w_hh, const float* b_hh, const float* x,
              const float* h_prev, float* h_out, float* gi_buf, float* gh_buf, int in_n, int h, int batch) {
  Mat gi(gi_buf, 3 * h, batch);
  Mat gh(gh_buf, 3 * h, batch);
  CMat hprev(h_prev, h, batch);
  gi.noalias() = CRowMat(w_ih, 3 * h, in_n) * CMat(x, in_n, batch);
  gh.noalias() = CRowMat(w_hh, 3 * h, h) * hprev;
  if (b_ih) {
    gi.colwise() += CVec(b_ih, 3 * h);
    gh.colwise() += CVec(b_hh, 3 * h);
  }
  // PyTorch gate order r, z, n: r and z are sigmoids of (W_i x + b_i + W_h h + b_h).
  auto rz = (gi.topRows(2 * h).array() + gh.topRows(2 * h).array());
  gi.topRows(2 * h).array() = ((-rz).exp() + 1.0f).inverse();
  auto r = gi.topRows(h).array();
  auto z = gi.middleRows(h, h).array();
  auto n = gi.bottomRows(h).array();
  n = (n + r * gh.bottomRows(h).array()).tanh();
  Mat(h_out, h, batch).array() = n + z * (hprev.array() - n);
}

void conv2d(const float* w, const float* bias, const float* x_all, float* y_all, float* col,
            const WdtNnConvShape* s, int batch) {
  const int kdim = s->c_in * s->k_h * s->k_w, pix = s->out_h * s->out_w;
  const int in_n = s->c_in * s->in_h * s->in_w, out_n = s->c_out * pix;
  CRowMat wm(w, s->c_out, kdim);
  for (int b = 0; b < batch; ++b) {
    const float* x = x_all + static_cast<std::ptrdiff_t>(b) * in_n;
    // im2col: row (c, i, j) of the kernel, column (oy, ox) of the output.
    float* dst = col;
    for (int c = 0; c < s->c_in; ++c)
      for (int i = 0; i < s->k_h; ++i)
        for (int j = 0; j < s->k_w; ++j)
          for (int oy = 0; oy < s->out_h; ++oy) {
            const int yy = oy * s->stride_h + i - s->pad_h;
            const bool row_in = yy >= 0 && yy < s->in_h;
            for (int ox = 0; ox < s->out_w; ++ox) {
              const int xx = ox * s->stride_w + j - s->pad_w;
              *dst++ = (row_in && xx >= 0 && xx < s->in_w) ? x[(c * s->in_h + yy) * s->in_w + xx] : 0.0f;
            }
          }
    RowMat y(y_all + static_cast<std::ptrdiff_t>(b) * out_n, s->c_out, pix);
    y.noalias() = wm * CRowMat(col, kdim, pix);
    if (bias) y.colwise() += CVec(bias, s->c_out);
  }
}

#ifdef WDT_NN_KERNEL_OBJECT
constexpr const char* kIsa = WDT_NN_KERNEL_OBJECT;  // "v2", "v3", "v4" (src/nn/kernels.cmake)
#else
constexpr const char* kIsa = "builtin";
#endif

// What Eigen vectorised this file for, from its own macros (the tests check that each -march
// took; Eigen's SimdInstructionSetsInUse() names neither AVX2 nor FMA).
constexpr const char* kSimd =
#if defined(EIGEN_VECTORIZE_AVX512)
    "AVX512 FMA AVX2 AVX SSE4.2"
#elif defined(EIGEN_VECTORIZE_AVX2) && defined(EIGEN_VECTORIZE_FMA)
    "FMA AVX2 AVX SSE4.2"
#elif defined(EIGEN_VECTORIZE_AVX)
    "AVX SSE4.2"
#elif defined(EIGEN_VECTORIZE_SSE4_2)
    "SSE4.2"
#else
    "no x86 SIMD"
#endif
    ;

const WdtNnKernels* kernel_table() {
  static const WdtNnKernels table = {WDT_NN_KERNEL_ABI,
                                     sizeof(WdtNnKernels),
                                     kIsa,
                                     kSimd,
                                     normalise,
                                     linear,
                                     relu,
                                     tanh_op,
                                     sigmoid,
                                     elu,
                                     softmax,
                                     gru_cell,
                                     conv2d};
  return &table;
}

}  // namespace

#ifdef WDT_NN_KERNEL_OBJECT
extern "C" __attribute__((visibility("default"))) const WdtNnKernels* wdt_nn_kernels(void) {
  return kernel_table();
}
#else
extern "C" const WdtNnKernels* wdt_nn_builtin_kernels(void) { return kernel_table(); }
#endif
