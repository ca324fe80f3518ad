#pragma once
// Power spectral density of a uniformly sampled signal by Welch's method.
//
// The series x_0 … x_{n−1} (sampling interval Δt, f_s = 1/Δt) is cut into K segments of N samples
// that start every S = N − round(overlap·N) samples; samples after the last whole segment are
// not used.  Each segment has its mean removed, is multiplied by the periodic Hann window
//     w_j = ½ (1 − cos(2π j / N)),   j = 0 … N−1,
// and transformed with a real FFT (Eigen's FFT module),  X_k = Σ_j w_j x̃_j e^{−2πi jk/N}.
// The one-sided density, averaged over the segments, is
//     P_k = c_k / (f_s Σ_j w_j²) · (1/K) Σ_segments |X_k|²,   f_k = k f_s / N,  k = 0 … ⌊N/2⌋,
// with c_k = 2 except c_0 = 1 and c_{N/2} = 1 (N even), so that by Parseval
//     Σ_k P_k Δf = (1/K) Σ_segments Σ_j (w_j x̃_j)² / Σ_j w_j²,   Δf = f_s / N:
// the window-weighted variance of the segments, ≈ the variance of a stationary signal
// (a sinusoid of amplitude A contributes A²/2).
//
// The peak frequency is refined by fitting a parabola through the logarithm of the three bins
// around the maximum (for a Hann window's Gaussian-like main lobe this is much less biased
// than a parabola through the density itself):
//     δ = ½ (ln P_{k−1} − ln P_{k+1}) / (ln P_{k−1} − 2 ln P_k + ln P_{k+1}),   f_peak = (k + δ) Δf.
#include <cstddef>
#include <limits>
#include <vector>

#include <Eigen/Core>

namespace dfdrl {

struct WelchSettings {
    /// Segment length N in samples; 0 = use segmentTime, or if that is 0 too, a quarter of the
    /// series (7 segments with 50% overlap), which trades resolution for variance.
    std::size_t segmentSamples = 0;
    /// Segment length in time (rounded to whole samples); used if segmentSamples is 0.
    double segmentTime = 0.0;
    /// Fraction of a segment shared with the next, in [0, 1).
    double overlap = 0.5;

    /// N for a series of n samples at interval dt. Throws InputError for a segment longer than the
    /// series, shorter than 8 samples, or an overlap outside [0, 1).
    std::size_t segmentLength(std::size_t n, double dt) const;
};

struct Spectrum {
    std::vector<double> frequency; // f_k [1/time]
    std::vector<double> density;   // P_k [signal² · time]
    double sampleInterval = 0.0;   // Δt
    std::size_t segmentLength = 0; // N
    std::size_t segmentStep = 0;   // S
    std::size_t nSegments = 0;     // K
    std::size_t samplesUsed = 0;   // (K − 1) S + N
    double meanSquare = 0.0;       // ⟨x²⟩ before the means were removed: the scale of round-off

    double segmentDuration() const { return segmentLength * sampleInterval; }
    double binWidth() const { return frequency.size() > 1 ? frequency[1] - frequency[0] : 0.0; }
    /// Σ_k P_k Δf.
    double integral() const;
    /// Frequency of the largest bin with fMin <= f <= fMax, excluding f = 0, refined by the
    /// log-parabola above (not refined at the ends of the range). 0 if the band has no bin or
    /// the fluctuation is round-off (∫P df < 1e-24 ⟨x²⟩: a constant signal).
    double peakFrequency(double fMin = 0.0, double fMax = std::numeric_limits<double>::infinity()) const;
};

/// The periodic Hann window of length N (w_0 = 0, w_{N/2} = 1, Σ w = N/2).
Eigen::VectorXd hannWindow(std::size_t N);

/// Welch PSD of samples x at interval dt (see the file comment).
Spectrum welchSpectrum(Eigen::Ref<const Eigen::VectorXd> x, double dt, const WelchSettings& settings);

/// The sampling interval of times t if they are uniform (to 1e-6 of a step); 0 otherwise.
double uniformInterval(const std::vector<double>& t);

/// Linear interpolation of (t, x) onto t_0 + j·dt, j = 0 … ⌊(t_end − t_0)/dt⌋ (for histories
/// written with an adaptive time step).
Eigen::VectorXd resampleUniform(const std::vector<double>& t, const std::vector<double>& x, double dt);

/// Strouhal number St = f · lRef / U∞.
inline double strouhalNumber(double frequency, double lRef, double UInf) {
    return frequency * lRef / UInf;
}

} // namespace dfdrl
