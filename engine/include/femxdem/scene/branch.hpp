#pragma once
// Branching a run: continuing from a checkpoint with changed solver
// settings — go back before the band forms and try another tolerance, more
// iterations or cuts — while the model, the mesh, the loading and the
// VEs stay those the checkpoint was written with. A branch is a new run
// folder; its parent folder is never written to.
//
// What may change: the Newton settings (macro.newton.*: tolerances,
// iterations, cuts, predictor, displacement test, restarts, acceptance of
// unconverged steps). Everything else (the physics, the mesh, the load step
// and target, which fix the step count and the committed state's meaning;
// the tangent settings, whose frozen operator is part of the state; the
// outputs, whose files the branch continues) must be equal.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace femxdem {

struct BranchChange {
  std::string key;                // dotted path, e.g. "macro.newton.max_cuts"
  nlohmann::json parent, branch;  // null where a side does not set the key
};

// The keys in which `branch` (a resolved scene) differs from `parent` (the
// resolved scene the checkpoint was written with), in key order. InputError
// naming the first key that a branch may not change, with both values.
std::vector<BranchChange> branch_changes(const nlohmann::json& parent,
                                         const nlohmann::json& branch);

// True for a dotted key a branch may change.
bool branch_may_change(const std::string& key);

}  // namespace femxdem
