// SPDX-License-Identifier: GPL-3.0-or-later
// Real FFT through FFTW3, one-sided amplitude and power spectra, Welch PSD and
// frequency-domain integration/differentiation.
//
// Conventions (N samples x_n at rate fs, Δf = fs/N):
//   DFT           X_k = Σ_n x_n e^{-2πikn/N}, k = 0 … ⌊N/2⌋ (unscaled, as FFTW computes it).
//   one-sided     c_k = 1 for k = 0 and, for even N, k = N/2 (Nyquist); c_k = 2 otherwise.
//   amplitude     A_k = c_k |X_k| / Σ w_n  — a sine of amplitude a on bin k reads a.
//   PSD           P_k = c_k |X_k|² / (fs Σ w_n²)  [units²/Hz]; with the rectangular window
//                 Σ_k P_k Δf = (1/N) Σ_n x_n² exactly (Parseval). With a window w the sum equals
//                 the mean square of w·x divided by the mean of w² (power-corrected).
//   bin k stands for the interval [(k−½)Δf, (k+½)Δf] clipped to [0, fs/2] (used by bands.hpp).
#pragma once

#include <complex>
#include <cstddef>
#include <memory>
#include <span>
#include <vector>

namespace railnoise::signal {

using Complex = std::complex<double>;

// Forward real DFT, X_k for k = 0 … ⌊N/2⌋, unscaled. FFTW plans are made once per size.
std::vector<Complex> real_fft(std::span<const double> x);
// Inverse of real_fft: x_n = (1/N) Σ_k X_k e^{+2πikn/N} with Hermitian symmetry; n is the
// time length N (spectrum.size() must be N/2 + 1).
std::vector<double> inverse_real_fft(std::span<const Complex> spectrum, std::size_t n);

// In-place complex DFT of a fixed size with an aligned buffer, for repeated transforms
// (wavelet transform). Forward: e^{-2πikn/N}; inverse: e^{+2πikn/N}, both unscaled.
class ComplexFft {
 public:
  ComplexFft(std::size_t n, bool inverse);
  ~ComplexFft();
  ComplexFft(const ComplexFft&) = delete;
  ComplexFft& operator=(const ComplexFft&) = delete;
  std::span<Complex> data();
  void execute();

 private:
  std::size_t n_;
  Complex* buffer_;
  void* plan_;
};

// Frequencies k·fs/N of the one-sided spectrum of N samples (Hz).
std::vector<double> rfft_frequencies(std::size_t n, double fs);

enum class Window { rectangular, hann, flat_top };
// Periodic (DFT-even) window of length n: Hann w = 0.5 − 0.5 cos(2πn/N); flat-top with the
// five-term cosine coefficients 0.21557895, 0.41663158, 0.277263158, 0.083578947, 0.006947368
// (the common "flattopwin" set, scallop loss < 0.01 dB).
std::vector<double> window_coefficients(Window window, std::size_t n);
// "rectangular", "hann", "flat_top".
const char* window_name(Window window);

struct Spectrum {
  std::vector<double> frequency;  // Hz, k·Δf
  std::vector<double> value;      // amplitude (signal units) or PSD (units²/Hz)
  double resolution = 0;          // Δf = fs / segment length (Hz)
  double sampling_rate = 0;       // fs (Hz)
  std::size_t segment_length = 0;
  std::size_t segments = 1;       // number of averaged segments (Welch)
};

// One-sided amplitude spectrum A_k (see header comment), coherent-gain corrected for the window.
Spectrum amplitude_spectrum(std::span<const double> x, double fs, Window window = Window::rectangular);
// One-sided PSD (periodogram) P_k in units²/Hz, window-power corrected.
Spectrum power_spectral_density(std::span<const double> x, double fs,
                                Window window = Window::rectangular);

enum class Detrend { none, mean, linear };
struct WelchOptions {
  std::size_t segment_length = 4096;  // samples per segment (clipped to the signal length)
  double overlap = 0.5;               // fraction of a segment shared with the next, [0, 1)
  Window window = Window::hann;
  Detrend detrend = Detrend::none;    // applied to each segment before windowing
};
// Welch (1967) PSD: mean of the window-power corrected periodograms of overlapping segments.
// Segments start every L − round(overlap·L) samples; trailing samples that do not fill a
// segment are not used.
Spectrum welch_psd(std::span<const double> x, double fs, const WelchOptions& options = {});

struct IntegrationOptions {
  int times = 1;                // 1: acceleration → velocity, 2: acceleration → displacement
  double highpass_corner = 1;   // Hz, corner f_c of the drift-suppressing high-pass (> 0)
  int highpass_order = 4;       // n of the Butterworth magnitude 1/√(1 + (f_c/f)^{2n})
};
// Integration in the frequency domain: Y_k = X_k · H_hp(f_k) / (i2πf_k)^times, with the
// zero-phase Butterworth high-pass magnitude H_hp(f) = 1/√(1 + (f_c/f)^{2n}); DC is set to 0.
// The record is treated as periodic (circular); for odd `times` the Nyquist bin is set to 0
// because (i2πf)^{-1} is imaginary there. Above the corner the result equals the analytic
// integral times H_hp(f) (e.g. 1 − 8·10⁻⁵ at 3 f_c for n = 4).
std::vector<double> integrate_spectral(std::span<const double> x, double fs,
                                       const IntegrationOptions& options = {});
// Differentiation Y_k = X_k (i2πf_k)^times (periodic record; Nyquist bin 0 for odd `times`).
std::vector<double> differentiate_spectral(std::span<const double> x, double fs, int times = 1);

}  // namespace railnoise::signal
