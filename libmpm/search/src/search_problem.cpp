#include "mpm/search/search_problem.h"

#include <stdexcept>
#include <string>

namespace mpm {

StateKey SearchProblem::indexedState(std::uint32_t index) {
  // Misuse, not an outcome: a problem that says it indexes its states must name them too.
  throw std::logic_error("SearchProblem::indexedState(" + std::to_string(index) +
                         "): the problem indexes its states (indexesStates()) but does not "
                         "override indexedState()");
}

}  // namespace mpm
