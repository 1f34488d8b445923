// Discrete Fourier transforms through FFTW 3 (Frigo & Johnson 2005, "The design and implementation
// of FFTW3", Proc. IEEE 93:216), the library behind MATLAB's fft and most published analysis code.
//
// Why FFTW and not Eigen's FFT module: FFTW is O(n log n) for every length, prime ones included (a
// Welch segment or a whole recording has whatever length the file gives), while the kissfft
// back-end of Eigen's unsupported module falls back to O(n·p) butterflies for a large prime factor.
//
// Plans are made with FFTW_ESTIMATE (no timing runs: the same plan, hence the same bits, on every
// run) and FFTW_UNALIGNED (so that any std::vector can be passed to the new-array execute
// functions), once per length and kind, under a mutex: FFTW's planner is not thread-safe, its
// execute functions are. Plans live until the process ends.
#include <fftw3.h>

#include <complex>
#include <map>
#include <mutex>
#include <stdexcept>
#include <utility>
#include <vector>

#include "swaylab/core/dsp.h"

namespace swaylab::dsp {

namespace {

enum class Kind { RealForward, RealInverse, ComplexForward };

// A length's plan of one kind, made on first use. The arrays given to the planner are only
// placeholders: FFTW_ESTIMATE neither reads nor writes them.
fftw_plan planFor(Kind kind, std::size_t n) {
    static std::mutex mutex;
    static std::map<std::pair<Kind, std::size_t>, fftw_plan> plans;
    std::lock_guard lock(mutex);
    auto& plan = plans[{kind, n}];
    if (plan) return plan;
    const int len = static_cast<int>(n);
    std::vector<double> re(n);
    std::vector<std::complex<double>> c(n / 2 + 1), c2(kind == Kind::ComplexForward ? n : 0);
    const unsigned flags = FFTW_ESTIMATE | FFTW_UNALIGNED;
    auto* cp = reinterpret_cast<fftw_complex*>(c.data());
    switch (kind) {
        case Kind::RealForward:
            plan = fftw_plan_dft_r2c_1d(len, re.data(), cp, flags);
            break;
        case Kind::RealInverse:
            plan = fftw_plan_dft_c2r_1d(len, cp, re.data(), flags);
            break;
        case Kind::ComplexForward: {
            std::vector<std::complex<double>> in(n);
            plan = fftw_plan_dft_1d(len, reinterpret_cast<fftw_complex*>(in.data()),
                                    reinterpret_cast<fftw_complex*>(c2.data()), FFTW_FORWARD, flags);
            break;
        }
    }
    if (!plan) throw std::runtime_error("FFTW could not plan a transform of length " + std::to_string(n));
    return plan;
}

fftw_complex* asFftw(std::complex<double>* p) {
    return reinterpret_cast<fftw_complex*>(p);  // the layout FFTW documents as compatible
}

}  // namespace

void realFft(const std::vector<double>& in, std::vector<std::complex<double>>& halfSpectrum) {
    const std::size_t n = in.size();
    halfSpectrum.assign(n / 2 + 1, {});
    if (n == 0) return;
    // r2c leaves its input intact for one-dimensional transforms (FFTW manual §4.3.2), but takes a
    // non-const pointer.
    fftw_execute_dft_r2c(planFor(Kind::RealForward, n), const_cast<double*>(in.data()),
                         asFftw(halfSpectrum.data()));
}

void inverseRealFft(const std::vector<std::complex<double>>& halfSpectrum, std::size_t n,
                    std::vector<double>& out) {
    out.assign(n, 0.0);
    if (n == 0) return;
    // c2r overwrites its input: a copy, with the imaginary parts of bin 0 (and n/2) dropped as for a
    // real signal.
    std::vector<std::complex<double>> spec(n / 2 + 1);
    for (std::size_t k = 0; k < spec.size() && k < halfSpectrum.size(); ++k) spec[k] = halfSpectrum[k];
    spec[0].imag(0.0);
    if (n % 2 == 0) spec[n / 2].imag(0.0);
    fftw_execute_dft_c2r(planFor(Kind::RealInverse, n), asFftw(spec.data()), out.data());
    const double scale = 1.0 / static_cast<double>(n);  // FFTW's inverse is unnormalised
    for (double& v : out) v *= scale;
}

void complexFft(const std::vector<std::complex<double>>& in, std::vector<std::complex<double>>& out) {
    const std::size_t n = in.size();
    out.assign(n, {});
    if (n == 0) return;
    fftw_execute_dft(planFor(Kind::ComplexForward, n), asFftw(const_cast<std::complex<double>*>(in.data())),
                     asFftw(out.data()));
}

}  // namespace swaylab::dsp
