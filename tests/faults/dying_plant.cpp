// A stand-in for the SUMO plant library (loaded through $ERGOPARK_SUMO_PLUGIN) whose plant says why on
// its standard error and aborts, as a failed assertion or std::terminate does in a worker process.
#include <cstdio>
#include <cstdlib>

extern "C" void* ergopark_make_sumo_plant(const void*) {
  std::fputs("dying_plant: cannot go on without a network\n", stderr);
  std::abort();
}
