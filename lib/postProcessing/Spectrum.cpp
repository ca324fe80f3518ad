#include "postProcessing/Spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include <unsupported/Eigen/FFT>

#include "core/Error.hpp"

namespace dfdrl {

std::size_t WelchSettings::segmentLength(std::size_t n, double dt) const {
    if (!(overlap >= 0.0 && overlap < 1.0))
        throw InputError(fmt::format("the segment overlap must be in [0, 1), not {}", overlap));
    std::size_t N = segmentSamples;
    if (N == 0 && segmentTime > 0.0)
        N = static_cast<std::size_t>(std::llround(segmentTime / dt));
    if (N == 0)
        N = n / 4;
    constexpr std::size_t minSamples = 8; // fewer cannot resolve a peak between three bins
    if (N > n)
        throw InputError(fmt::format("the series has {} samples ({:.6g} time units) but one segment needs {} "
                                     "({:.6g} time units): shorten the segment or lengthen the window",
                                     n, n * dt, N, N * dt));
    if (N < minSamples)
        throw InputError(
            fmt::format("a segment of {} samples is too short for a spectrum (at least {}; the series "
                        "has {})",
                        N, minSamples, n));
    return N;
}

double Spectrum::integral() const {
    double sum = 0.0;
    for (double p : density)
        sum += p;
    return sum * binWidth();
}

double Spectrum::peakFrequency(double fMin, double fMax) const {
    std::size_t best = 0;
    bool found = false;
    for (std::size_t k = 1; k < frequency.size(); ++k) {
        if (frequency[k] < fMin || frequency[k] > fMax)
            continue;
        if (!found || density[k] > density[best]) {
            best = k;
            found = true;
        }
    }
    // A constant signal leaves only round-off after its mean is removed: no peak to find.
    if (!found || !(density[best] > 0.0) || integral() <= 1e-24 * meanSquare)
        return 0.0;
    if (best + 1 >= frequency.size() || best < 1)
        return frequency[best];
    const double a = density[best - 1], b = density[best], c = density[best + 1];
    // The logarithm needs positive neighbours; a zero (an exact, noise-free bin) falls back to
    // the parabola through the densities themselves.
    const bool useLog = a > 0.0 && b > 0.0 && c > 0.0;
    const double la = useLog ? std::log(a) : a, lb = useLog ? std::log(b) : b, lc = useLog ? std::log(c) : c;
    const double curvature = la - 2.0 * lb + lc;
    if (!(curvature < 0.0))
        return frequency[best];
    const double delta = 0.5 * (la - lc) / curvature;
    return frequency[best] + std::clamp(delta, -0.5, 0.5) * binWidth();
}

Eigen::VectorXd hannWindow(std::size_t N) {
    Eigen::VectorXd w(static_cast<Eigen::Index>(N));
    for (std::size_t j = 0; j < N; ++j)
        w[static_cast<Eigen::Index>(j)] = 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * j / N));
    return w;
}

Spectrum welchSpectrum(Eigen::Ref<const Eigen::VectorXd> x, double dt, const WelchSettings& settings) {
    if (!(dt > 0.0))
        throw InputError(fmt::format("the sampling interval must be positive, not {}", dt));
    const std::size_t n = static_cast<std::size_t>(x.size());
    const std::size_t N = settings.segmentLength(n, dt);
    const std::size_t overlapSamples = static_cast<std::size_t>(std::llround(settings.overlap * N));
    const std::size_t step = std::max<std::size_t>(1, N - overlapSamples);
    const std::size_t K = 1 + (n - N) / step;
    const std::size_t nBins = N / 2 + 1;
    const double fs = 1.0 / dt;

    const Eigen::VectorXd w = hannWindow(N);
    const double windowPower = w.squaredNorm();

    Eigen::FFT<double> fft;
    fft.SetFlag(Eigen::FFT<double>::HalfSpectrum); // a real signal: bins 0 … N/2 only
    std::vector<double> segment(N);
    std::vector<std::complex<double>> X;
    std::vector<double> power(nBins, 0.0);
    for (std::size_t s = 0; s < K; ++s) {
        const Eigen::Index start = static_cast<Eigen::Index>(s * step);
        const double mean = x.segment(start, static_cast<Eigen::Index>(N)).mean();
        for (std::size_t j = 0; j < N; ++j)
            segment[j] = w[static_cast<Eigen::Index>(j)] * (x[start + static_cast<Eigen::Index>(j)] - mean);
        fft.fwd(X, segment);
        for (std::size_t k = 0; k < nBins; ++k)
            power[k] += std::norm(X[k]);
    }

    Spectrum spectrum;
    spectrum.sampleInterval = dt;
    spectrum.segmentLength = N;
    spectrum.segmentStep = step;
    spectrum.nSegments = K;
    spectrum.samplesUsed = (K - 1) * step + N;
    spectrum.meanSquare =
        x.head(static_cast<Eigen::Index>(spectrum.samplesUsed)).squaredNorm() / spectrum.samplesUsed;
    spectrum.frequency.resize(nBins);
    spectrum.density.resize(nBins);
    for (std::size_t k = 0; k < nBins; ++k) {
        // DC and (for even N) Nyquist have no mirror image in the discarded half.
        const bool unpaired = k == 0 || (N % 2 == 0 && k == N / 2);
        const double oneSided = unpaired ? 1.0 : 2.0;
        spectrum.frequency[k] = k * fs / N;
        spectrum.density[k] = oneSided * power[k] / (K * fs * windowPower);
    }
    return spectrum;
}

double uniformInterval(const std::vector<double>& t) {
    if (t.size() < 2)
        return 0.0;
    const double dt = (t.back() - t.front()) / (t.size() - 1);
    for (std::size_t i = 1; i < t.size(); ++i)
        if (std::abs(t[i] - t[i - 1] - dt) > 1e-6 * dt)
            return 0.0;
    return dt;
}

Eigen::VectorXd resampleUniform(const std::vector<double>& t, const std::vector<double>& x, double dt) {
    DFDRL_ASSERT(t.size() == x.size() && t.size() >= 2 && dt > 0.0);
    const std::size_t n =
        static_cast<std::size_t>(std::floor((t.back() - t.front()) / dt * (1.0 + 1e-12))) + 1;
    Eigen::VectorXd y(static_cast<Eigen::Index>(n));
    std::size_t i = 0;
    for (std::size_t j = 0; j < n; ++j) {
        const double tj = t.front() + j * dt;
        while (i + 2 < t.size() && t[i + 1] < tj)
            ++i;
        const double s = std::clamp((tj - t[i]) / (t[i + 1] - t[i]), 0.0, 1.0);
        y[static_cast<Eigen::Index>(j)] = x[i] + s * (x[i + 1] - x[i]);
    }
    return y;
}

} // namespace dfdrl
