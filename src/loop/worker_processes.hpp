#pragma once
// Batches of an ensemble in forked worker processes: libsumo runs one simulation per process, so
// parallel SUMO runs need processes. Each worker builds its own plant after the fork and sends each
// finished batch's statistics (bit-exact) through a pipe; the parent merges them in batch order.
#include "loop/ensemble.hpp"

#include <exception>

namespace ergopark::loop {

// Runs batches [merge.next(), options.batches()) on options.workers processes, each batch sent to the
// next free worker. Returns the failure that stopped it (an Interrupted if a stop was requested),
// or null when every batch merged. The parent must not have started SUMO.
std::exception_ptr run_in_worker_processes(const FeedbackLoop& loop, const PlantFactory& make_plant,
                                           const SignalLayout& layout, const EnsembleOptions& options,
                                           OrderedMerge& merge);

}  // namespace ergopark::loop
