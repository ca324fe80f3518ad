#pragma once
// Welch spectra of a force history's C_D and C_L on the same segments, and the psd.dat file that
// forceSpectrum and dfEval write (columns f St PSD_Cd PSD_Cl, the method in the header).  A
// history with a varying time step is first interpolated linearly onto its mean step.
#include <filesystem>

#include "postProcessing/ForceHistory.hpp"
#include "postProcessing/Spectrum.hpp"

namespace dfdrl {

struct ForceSpectra {
    Spectrum cd, cl;
    double dt = 0.0;        // of the samples transformed
    bool resampled = false; // the history's steps were not uniform
};

/// The spectra of columns Cd and Cl of `history` (at least two samples; InputError naming its files
/// otherwise).
ForceSpectra forceSpectra(const ForceHistory& history, const WelchSettings& welch);

/// Writes psd.dat for `spectra` of `history`.
void writeForceSpectra(const std::filesystem::path& file, const ForceHistory& history,
                       const ForceSpectra& spectra, const WelchSettings& welch, double lRef, double UInf);

} // namespace dfdrl
