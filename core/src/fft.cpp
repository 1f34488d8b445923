// Discrete Fourier transforms through FFTW 3 (Frigo & Johnson 2005, "The design and implementation
// of FFTW3", Proc. IEEE 93:216), the library behind MATLAB's fft and most published analysis code.
//
// Why FFTW and not Eigen's FFT module: FFTW is O(n log n) for every length, prime ones included (a
// Welch segment or a whole recording has whatever length the file gives), while the kissfft
// back-end of Eigen's unsupported module falls back to O(n·p) butterflies for a large prime factor.
//
// Plans are made once per length and kind, under a mutex (FFTW's planner is not thread-safe, its
// execute functions are), with FFTW_ESTIMATE: no timing runs, so the same plan, hence the same bits,
// on every run. They are made for arrays from fftw_malloc, which all have the same alignment, and
// executed only on such arrays (RealTransform's), so FFTW's vector codelets apply. Plans live until
// the process ends.
#include <fftw3.h>

#include <algorithm>
#include <map>
#include <mutex>
#include <new>
#include <stdexcept>
#include <tuple>

#include "swaylab/core/dsp.h"

namespace swaylab::dsp {

namespace {

enum class Kind { RealForward, RealInverse, ComplexForward };

fftw_complex* asFftw(std::complex<double>* p) {
    return reinterpret_cast<fftw_complex*>(p);  // the layout FFTW documents as compatible
}

template <class T>
T* alignedArray(std::size_t count) {
    void* p = fftw_malloc(std::max<std::size_t>(1, count) * sizeof(T));
    if (!p) throw std::bad_alloc();
    return static_cast<T*>(p);
}

// A length's plan of one kind, made on first use with placeholder arrays (FFTW_ESTIMATE neither
// reads nor writes them) of fftw_malloc's alignment.
fftw_plan planFor(Kind kind, std::size_t n) {
    static std::mutex mutex;
    static std::map<std::tuple<Kind, std::size_t>, fftw_plan> plans;
    std::lock_guard lock(mutex);
    fftw_plan& plan = plans[{kind, n}];
    if (plan) return plan;
    const int len = static_cast<int>(n);
    double* re = alignedArray<double>(n);
    auto* a = alignedArray<std::complex<double>>(n);
    auto* b = alignedArray<std::complex<double>>(n);
    switch (kind) {
        case Kind::RealForward:
            plan = fftw_plan_dft_r2c_1d(len, re, asFftw(a), FFTW_ESTIMATE);
            break;
        case Kind::RealInverse:
            plan = fftw_plan_dft_c2r_1d(len, asFftw(a), re, FFTW_ESTIMATE);
            break;
        case Kind::ComplexForward:
            plan = fftw_plan_dft_1d(len, asFftw(a), asFftw(b), FFTW_FORWARD, FFTW_ESTIMATE);
            break;
    }
    fftw_free(re);
    fftw_free(a);
    fftw_free(b);
    if (!plan) throw std::runtime_error("FFTW could not plan a transform of length " + std::to_string(n));
    return plan;
}

}  // namespace

RealTransform::RealTransform(std::size_t n)
    : n_(n), real_(alignedArray<double>(n)), spectrum_(alignedArray<std::complex<double>>(n / 2 + 1)) {}

RealTransform::~RealTransform() {
    fftw_free(real_);
    fftw_free(spectrum_);
}

void RealTransform::forward() {
    if (n_ > 0) fftw_execute_dft_r2c(planFor(Kind::RealForward, n_), real_, asFftw(spectrum_));
}

void RealTransform::inverse() {
    if (n_ == 0) return;
    spectrum_[0].imag(0.0);  // as for a real signal
    if (n_ % 2 == 0) spectrum_[n_ / 2].imag(0.0);
    fftw_execute_dft_c2r(planFor(Kind::RealInverse, n_), asFftw(spectrum_), real_);
    const double scale = 1.0 / static_cast<double>(n_);  // FFTW's inverse is unnormalised
    for (std::size_t i = 0; i < n_; ++i) real_[i] *= scale;
}

void realFft(const std::vector<double>& in, std::vector<std::complex<double>>& halfSpectrum) {
    RealTransform t(in.size());
    std::copy(in.begin(), in.end(), t.real());
    t.forward();
    halfSpectrum.assign(t.spectrum(), t.spectrum() + t.bins());
}

void inverseRealFft(std::vector<std::complex<double>> spec, std::size_t n, std::vector<double>& out) {
    RealTransform t(n);
    spec.resize(t.bins());
    std::copy(spec.begin(), spec.end(), t.spectrum());
    t.inverse();
    out.assign(t.real(), t.real() + n);
}

void complexFft(const std::vector<std::complex<double>>& in, std::vector<std::complex<double>>& out) {
    const std::size_t n = in.size();
    out.assign(n, {});
    if (n == 0) return;
    auto* a = alignedArray<std::complex<double>>(n);
    auto* b = alignedArray<std::complex<double>>(n);
    std::copy(in.begin(), in.end(), a);
    fftw_execute_dft(planFor(Kind::ComplexForward, n), asFftw(a), asFftw(b));
    std::copy(b, b + n, out.begin());
    fftw_free(a);
    fftw_free(b);
}

}  // namespace swaylab::dsp
