// forceSpectrum: power spectral density of the drag and lift coefficients written by the
// forceCoeffs function object, by Welch's method (lib/postProcessing/Spectrum.hpp), and the
// Strouhal numbers of their peaks.
//
//   forceSpectrum -case DIR [-function forceCoeffs] [-from T] [-to T] [-segment T] [-overlap F]
//                 [-lRef L] [-UInf U]
//
// Reads postProcessing/<function>/<startTime>/coefficient.dat of every start time (restarts
// merged), writes postProcessing/<function>/spectrum/psd.dat with the columns f St PSD_Cd PSD_Cl,
// and prints St of the C_L peak (the shedding frequency) and of the C_D peak (≈ 2 St).
// docs/post-processing.md describes the method and the output.
#include <cmath>
#include <limits>

#include "core/Application.hpp"
#include "core/Error.hpp"
#include "core/Log.hpp"
#include "io/CaseDirectory.hpp"
#include "postProcessing/ForceHistory.hpp"
#include "postProcessing/ForceSpectra.hpp"

using namespace dfdrl;

int main(int argc, char** argv) {
    const std::vector<ApplicationOption> options = {
        {"function", true, "name of the forceCoeffs function object (default: forceCoeffs)"},
        {"from", true, "first time of the window (default: the first sample)"},
        {"to", true, "last time of the window (default: the last sample)"},
        {"segment", true, "Welch segment length in time units (default: a quarter of the window)"},
        {"overlap", true, "overlap fraction of consecutive segments, in [0, 1) (default: 0.5)"},
        {"lRef", true, "reference length for St (default: the file header's lRef, else 0.1)"},
        {"UInf", true, "reference speed for St (default: the file header's magUInf, else 1)"},
    };
    return runApplication(
        argc, argv, "forceSpectrum",
        "Welch power spectral density of Cd and Cl and the Strouhal numbers of their peaks.", options,
        [](const ApplicationArgs& args) {
            // 1. The history, restarts merged, over the window.
            const CaseDirectory cd(args.caseDir);
            const std::string function = args.get("function", "forceCoeffs");
            const ForceHistory all = ForceHistory::readFunctionObject(cd.root(), function);
            all.requireColumns({"Cd", "Cl"});
            const double from = args.number("from", -std::numeric_limits<double>::infinity());
            const double to = args.number("to", std::numeric_limits<double>::infinity());
            const ForceHistory history = all.window(from, to);
            const double lRef = args.positiveNumber("lRef", all.metadataNumber("lRef").value_or(0.1));
            const double UInf = args.positiveNumber("UInf", all.metadataNumber("magUInf").value_or(1.0));

            // 2. Welch PSDs of both coefficients, on the same segments (a varying step is resampled).
            WelchSettings welch;
            welch.segmentTime = args.number("segment", 0.0);
            if (args.has("segment") && !(welch.segmentTime > 0.0))
                throw InputError(fmt::format("option -segment: must be positive, not {}", welch.segmentTime));
            welch.overlap = args.number("overlap", 0.5);
            const ForceSpectra spectra = forceSpectra(history, welch);
            const Spectrum& psdCd = spectra.cd;
            const Spectrum& psdCl = spectra.cl;
            const std::vector<double>& t = history.time();
            const double dt = spectra.dt;
            if (spectra.resampled)
                log::info("Non-uniform time steps: interpolated linearly onto dt = {:.6g}", dt);

            // 3. psd.dat, with the method in its header.
            const std::filesystem::path file =
                cd.root() / "postProcessing" / function / "spectrum" / "psd.dat";
            writeForceSpectra(file, history, spectra, welch, lRef, UInf);

            // 4. The peaks.
            const double fCl = psdCl.peakFrequency(), fCd = psdCd.peakFrequency();
            log::info("Window [{:.6g}, {:.6g}]: {} samples, dt = {:.6g}", t.front(), t.back(), t.size(), dt);
            log::info("Welch: Hann window, {} segments of {} samples ({:.6g}), overlap {}, df = {:.6g}",
                      psdCl.nSegments, psdCl.segmentLength, psdCl.segmentLength * dt, welch.overlap,
                      psdCl.binWidth());
            log::info("lRef = {}, UInf = {}", lRef, UInf);
            log::info("Cl peak: f = {:.6g}  St = {:.6g}", fCl, strouhalNumber(fCl, lRef, UInf));
            log::info("Cd peak: f = {:.6g}  St = {:.6g}  ({:.3g} x the Cl peak)", fCd,
                      strouhalNumber(fCd, lRef, UInf), fCl > 0.0 ? fCd / fCl : 0.0);
            // The log-parabola is only as good as the main lobe is resolved: a few periods a segment.
            if (fCl * psdCl.segmentDuration() < 4.0)
                log::warning(
                    "a segment holds only {:.2g} periods of the Cl peak: St is unreliable; lengthen -segment "
                    "(or the window)",
                    fCl * psdCl.segmentDuration());
            log::info("Wrote {}", file.string());
            return 0;
        });
}
