// How long a cache line takes to go from one core to the other: two threads pass a
// counter back and forth, each waiting for the other's write. On a shared host the
// hypervisor may place the two virtual cores on the same core complex (a line moves in
// tens of nanoseconds) or on different ones (hundreds); the lines that a 2-thread
// force pass shares at the boundary between the threads' runs pay this, so it is
// printed beside every 2-thread figure (bench/README, "What the host decides").
#pragma once

namespace bench {

// One-way time in nanoseconds, the mean over `round_trips` round trips between two
// OpenMP threads (one per core on a machine with two or more).
double coreToCoreNanoseconds(long round_trips = 200000);

}  // namespace bench
