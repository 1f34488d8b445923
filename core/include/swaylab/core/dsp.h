#pragma once
// Signal processing primitives. Pure functions, SI units, uniform sampling at fs [Hz].
#include <complex>
#include <cstddef>
#include <string>
#include <utility>

#include "swaylab/core/conventions.h"
#include "swaylab/core/types.h"

namespace swaylab::dsp {

double mean(const Series& x);
/// The smallest and the largest finite value of x (NaN and ±∞ are skipped; {+∞, −∞} when there is
/// none).
std::pair<double, double> extremes(const Series& x);
Series demeaned(const Series& x);
/// Removes a least-squares line (Detrend::Linear), the mean (Constant), or nothing.
void detrendInPlace(Series& x, Detrend how);
/// Cumulative trapezoidal integral, starting at 0 [unit·s].
Series cumulativeTrapezoid(const Series& x, double fs);
/// Central-difference derivative (one-sided at the ends) [unit/s].
Series derivative(const Series& x, double fs);

/// A cascade of second-order sections (direct form II transposed), normalised so a0 = 1.
struct Biquad {
    double b0, b1, b2, a1, a2;
};
struct SosFilter {
    std::vector<Biquad> sections;
    double dcGain() const;
};
/// Butterworth low-pass of even `order` at cut-off fc [Hz] (bilinear transform, pre-warped).
SosFilter butterworthLowpass(int order, double fc, double fs);
/// Butterworth high-pass of even `order` at fc [Hz].
SosFilter butterworthHighpass(int order, double fc, double fs);
/// Zero-phase forward–backward filtering with odd-reflection padding and steady-state initial
/// conditions. The magnitude response is squared.
Series filtfilt(const SosFilter& f, const Series& x, double fs, double fc);
/// Zero-phase Butterworth low-pass whose *effective* −3 dB point is fc after the forward–backward
/// pass: the design cut-off is corrected by C = (√2 − 1)^(1/(2·order)) (Winter 2009, §3.4.4.3).
Series zeroPhaseLowpass(const Series& x, double fs, double fc, int orderPerPass = 2);
/// The design cut-off used by zeroPhaseLowpass for an effective cut-off fc [Hz].
double correctedCutoff(double fc, double fs, int orderPerPass);

/// The zero-phase filter a²/(a² + ω²) (a [rad/s]): unity DC gain, impulse response (a/2)·e^(−a|t|).
/// O(N) form: a causal and an anti-causal first-order recursion (the two halves of the partial
/// fractions, bilinear transform); the ends are extended by odd reflection over 6 time constants.
Series twoSidedExponential(const Series& x, double fs, double a);
/// The same filter applied in the frequency domain: mean removal, odd (reflective) padding of
/// `padSeconds` at each end, FFT, multiplication by a²/(a²+ω²), inverse FFT.
Series twoSidedExponentialFft(const Series& x, double fs, double a, double padSeconds);

/// One-sided power spectral density [unit²/Hz] (Welch 1967) with a periodic Hann window,
/// density scaling and per-segment detrending; semantics of scipy.signal.welch.
struct Spectrum {
    Series f;  // [Hz]
    Series p;  // [unit²/Hz]
};
Spectrum welch(const Series& x, double fs, std::size_t nperseg, std::size_t noverlap, std::size_t nfft,
               Detrend detrend);

/// Linear resampling after an anti-alias zero-phase low-pass at 0.45·min(fs, fsOut) when down-sampling.
Series resample(const Series& x, double fs, double fsOut);

/// SWARII, the sliding windows weighted averaged interpolation (Audiffren J, Contal E 2016, Sensors
/// 16:1208), as its authors' code applies it (SWARII.resample, in the toolbox of Quijoux et al.
/// 2021): samples before 0.1 s, the first and the last are dropped, and so are isolated artefacts
/// (a jump of the planar path ch[0], ch[1] by more than 0.02 m that returns within 0.005 m one or
/// two samples later; [m], the code's 2 cm and 0.5 cm); then every 1/fsOut s from the first sample
/// kept, while before the last, the average of the samples within ±0.04 s (less 0.5 µs), each
/// weighted by the time it stands for (half-way to its neighbours, within the window); windows
/// without a sample are filled by linear interpolation between their neighbours.
struct SwariiResult {
    std::vector<Series> channels;  // one per input channel, at fsOut
    double first_s = 0;            // time of the first output sample [s] (t's origin)
    std::size_t artefacts = 0;     // samples dropped as artefacts
    std::size_t empty_windows = 0;
};
/// t: the samples' times [s], increasing; every channel as long as t (and at least 3 samples).
SwariiResult swarii(const Series& t, const std::vector<const Series*>& channels, double fsOut);

/// scipy.signal.butter(order, fc/(fs/2)) as its transfer function (b, a), a[0] = 1.
std::pair<std::vector<double>, std::vector<double>> butterworthTransferFunction(int order, double fc,
                                                                                double fs);
/// scipy.signal.filtfilt(b, a, x) with its defaults: odd extension by 3·max(len(a), len(b)) samples,
/// steady-state initial conditions (lfilter_zi) scaled by the first value of each pass, direct
/// form II transposed. Throws AnalysisError when x is not longer than the extension.
Series filtfiltTransferFunction(const std::vector<double>& b, const std::vector<double>& a, const Series& x);
/// The low-pass of Conventions::LowpassDesign::Scipy: butter(order, fc) run by filtfilt as above.
Series scipyLowpass(const Series& x, double fs, double fc, int order = 4);

/// The first derivative by Savitzky–Golay polynomial least squares [unit/s] (scipy.signal.
/// savgol_filter(x, window, order, deriv=1, delta=1/fs), mode "interp": the ends from the
/// polynomial fitted to the first and the last window). window odd, order < window, x.size() >= window.
Series savgolDerivative(const Series& x, double fs, int window = 5, int order = 3);

/// A real Fourier transform of one length with its own buffers, aligned for FFTW's vector code: fill
/// real() (n values), forward() gives spectrum() (n/2 + 1 bins, X[k] = Σ x[t]·e^{-2πi kt/n}); or fill
/// spectrum(), inverse() gives real() with the 1/n (the spectrum is overwritten; the imaginary parts
/// of bins 0 and n/2 are ignored, as for a real signal). One object serves many transforms of its
/// length; several objects may transform at once from several threads.
class RealTransform {
  public:
    explicit RealTransform(std::size_t n);
    ~RealTransform();
    RealTransform(const RealTransform&) = delete;
    RealTransform& operator=(const RealTransform&) = delete;
    std::size_t size() const { return n_; }
    std::size_t bins() const { return n_ / 2 + 1; }
    double* real() { return real_; }
    std::complex<double>* spectrum() { return spectrum_; }
    void forward();
    void inverse();

  private:
    std::size_t n_;
    double* real_;
    std::complex<double>* spectrum_;
};

/// The same for one transform of data in vectors (core/src/fft.cpp, FFTW 3). Forward: X[k] = Σ x[t]·e^{-2πi
/// kt/n}; the inverse includes the 1/n. realFft gives the half spectrum (n/2 + 1 bins) of any length;
/// inverseRealFft takes it back to n real samples (imaginary parts of the 0 and n/2 bins are ignored,
/// as for a real signal; the spectrum is taken by value: move it in when it is not needed after).
/// Safe to call from several threads at once.
void realFft(const std::vector<double>& in, std::vector<std::complex<double>>& halfSpectrum);
void inverseRealFft(std::vector<std::complex<double>> halfSpectrum, std::size_t n, std::vector<double>& out);
void complexFft(const std::vector<std::complex<double>>& in, std::vector<std::complex<double>>& out);
/// The smallest even n' >= max(n, 8) whose only prime factors are 2, 3 and 5 (fast FFT sizes).
std::size_t fastFftSize(std::size_t n);

/// v rounded to 10^-decimals (0..9), as a device's resolution gives it: nearbyint(v·10^k) / 10^k,
/// the same double a decimal text such as "123.45" parses to, and +0 rather than -0. Non-finite
/// values and decimals < 0 leave v unchanged.
double roundToDecimals(double v, int decimals);

/// Linear interpolation of y(t) (t ascending) at ti.
double interpolate(const Series& t, const Series& y, double ti);

}  // namespace swaylab::dsp
