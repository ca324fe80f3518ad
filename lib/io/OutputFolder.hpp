#pragma once
// Folders a program makes for its outputs and may replace on a later run. A program clears only
// what it made itself: each folder it creates gets a marker file naming the program, and a folder
// that holds files but no such marker is never cleared (it may be a case, its mesh, a training).
#include <filesystem>
#include <string>

namespace dfdrl {

/// The marker file's name, inside each output folder: ".dfdrl-output", whose first line names the program.
extern const char* const outputFolderMarker;

/// Makes `dir` an empty output folder of `program`: creates it (and its parents) with the marker,
/// takes it as it is if it is an empty folder, or clears it if an earlier run of `program` made it.
/// Anything else (a file, a folder with files and no marker of `program`) is an InputError that
/// names `dir` and `option` (the command-line option or key that chose it).
void replaceOutputFolder(const std::filesystem::path& dir, const std::string& program,
                         const std::string& option);

/// Refuses (InputError naming `option`) an output folder that is the case `caseDir`, contains it,
/// or lies inside one of the case's own entries (settings, mesh, time folders, the outputs of other
/// programs: any folder of the case without a marker). A new folder directly in the case is fine.
void checkOutputFolderPlace(const std::filesystem::path& dir, const std::filesystem::path& caseDir,
                            const std::string& option);

/// Whether `inner` is `outer` or lies inside it, after resolving symbolic links and "..".
bool pathIsWithin(const std::filesystem::path& inner, const std::filesystem::path& outer);

} // namespace dfdrl
