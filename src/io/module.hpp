#pragma once
// ergopark's run-time modules, the SUMO plant and MPI ensembles: shared libraries loaded (dlopen) on
// first use, so that a run needing neither never maps them and what they pull in (SUMO's ~230 shared
// libraries, OpenMPI's ~10: a few milliseconds of every start, page faults being dear in VMs).
#include <string>

namespace ergopark::io {

// The symbol `name` of the module at $env_override if set, else at default_path, loading the module on
// first use with RTLD_NOW | RTLD_GLOBAL (OpenMPI's own components resolve against libmpi). Throws
// InputFileError (bad input) naming the file, $env_override and the reason when the module the variable
// names is no regular file, no library or lacks the symbol; else std::runtime_error naming `what`, the
// file and the loader's reason.
void* module_symbol(const char* what, const char* env_override, const std::string& default_path, const char* name);

}  // namespace ergopark::io
