// SPDX-License-Identifier: Apache-2.0
// The exact tree search compiled once for the problems the planners search: the geolocation
// team (GeolocationPlanner, coordinate descent, the greedy and MPC strategies) and the SPLAM
// robot. Every other unit sees only the declarations (the extern templates of
// exhaustive_tree_search.h) and links to these.
#include "igmpc/planning/exhaustive_tree_search.h"

#include "igmpc/planning/exhaustive_tree_search_impl.h"

namespace igmpc {

template class ExhaustiveTreeSearch<GeolocationPrediction>;
template class ExhaustiveTreeSearch<SplamPrediction>;

}  // namespace igmpc
