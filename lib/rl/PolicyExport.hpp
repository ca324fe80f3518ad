#pragma once
// A policy in a form any framework can load, and back (docs/python.md, "Policies outside dfdrl"):
//
//   NAME.json   what the numbers mean: the actor's layer sizes and activations, how its output
//               becomes the action, the state lifting (history, scales, standardisation and its
//               statistics), and the name of the weights file
//   NAME.npz    the actor's weights as NumPy arrays (np.load): W0, b0, W1, b1, … in float32, W_l of
//               shape (out, in) as torch.nn.Linear's weight, so that y = W_l x + b_l
//
// The JSON is the entry point: `dfEval -policy NAME.json` and the `policy` controller run an
// exported (or hand-made) policy as they run a policy file, and python/dfdrl/policy.py loads it
// into NumPy or PyTorch.  Statistics are written with the shortest decimals that read back to the
// same doubles, the weights as the float32 they are, so an export read back acts bit for bit as
// the policy it came from.
#include <filesystem>

#include "rl/Checkpoint.hpp"

namespace dfdrl::rl {

/// Writes `json` and its weights beside it (the same name with .npz), each atomically.
void exportPolicy(const Policy& policy, const std::filesystem::path& json);
/// Reads an exported policy; InputError naming file:line:key for a bad description, IOError for the weights.
Policy importPolicy(const std::filesystem::path& json);
/// Whether readPolicy should read `file` as an export (its name ends in .json).
bool isExportedPolicy(const std::filesystem::path& file);

} // namespace dfdrl::rl
