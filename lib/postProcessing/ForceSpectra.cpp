#include "postProcessing/ForceSpectra.hpp"

#include "postProcessing/FunctionObject.hpp"

namespace dfdrl {

ForceSpectra forceSpectra(const ForceHistory& history, const WelchSettings& welch) {
    history.requireColumns({"Cd", "Cl"});
    if (history.size() < 2)
        throw InputError(
            fmt::format("{}: only {} sample(s) in the window", history.describeSources(), history.size()));
    const std::vector<double>& t = history.time();
    ForceSpectra s;
    s.dt = uniformInterval(t);
    s.resampled = s.dt == 0.0;
    if (s.resampled)
        s.dt = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
    const auto samples = [&](const std::string& name) -> Eigen::VectorXd {
        const std::vector<double>& x = history.column(name);
        if (s.resampled)
            return resampleUniform(t, x, s.dt);
        return Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
    };
    s.cd = welchSpectrum(samples("Cd"), s.dt, welch);
    s.cl = welchSpectrum(samples("Cl"), s.dt, welch);
    return s;
}

void writeForceSpectra(const std::filesystem::path& file, const ForceHistory& history, const ForceSpectra& s,
                       const WelchSettings& welch, double lRef, double UInf) {
    const std::vector<double>& t = history.time();
    DatFile out(file,
                {"Power spectral density of the force coefficients (Welch)",
                 fmt::format("source  : {}", history.describeSources()),
                 fmt::format("time    : [{:.10g}, {:.10g}], {} samples, dt = {:.6g}{}", t.front(), t.back(),
                             t.size(), s.dt, s.resampled ? " (resampled linearly)" : ""),
                 fmt::format("window  : Hann (periodic), segment {} samples = {:.6g}, overlap {}, "
                             "{} segments, mean removed per segment",
                             s.cl.segmentLength, s.cl.segmentLength * s.dt, welch.overlap, s.cl.nSegments),
                 "scaling : one-sided density [1/frequency], sum(PSD) df = variance",
                 fmt::format("lRef    : {}", lRef), fmt::format("magUInf : {}", UInf),
                 fmt::format("St(Cl)  : {:.6g}", strouhalNumber(s.cl.peakFrequency(), lRef, UInf)),
                 fmt::format("St(Cd)  : {:.6g}", strouhalNumber(s.cd.peakFrequency(), lRef, UInf)), ""},
                {"f", "St", "PSD_Cd", "PSD_Cl"});
    for (std::size_t k = 0; k < s.cl.frequency.size(); ++k) {
        const double f = s.cl.frequency[k];
        out.writeRow(f, {strouhalNumber(f, lRef, UInf), s.cd.density[k], s.cl.density[k]});
    }
}

} // namespace dfdrl
