// Counting the cells of a width x height grid reachable from one cell
// through 4-adjacent cells a predicate admits (connectivity checks of env
// tests: free space, one UAV's region).
#pragma once

#include <vector>

namespace swarmrl::testing {

// Cells reachable from `from` (itself included, if admitted) through cells c
// with admit(c); cells are y * width + x.
template <class Admit>
int reachable_cells(int width, int height, int from, Admit admit) {
  if (!admit(from)) return 0;
  std::vector<bool> seen(static_cast<std::size_t>(width * height), false);
  std::vector<int> stack = {from};
  seen[from] = true;
  int count = 0;
  while (!stack.empty()) {
    const int c = stack.back();
    stack.pop_back();
    ++count;
    const int x = c % width, y = c / width;
    for (const int n : {y + 1 < height ? c + width : -1, x + 1 < width ? c + 1 : -1, y > 0 ? c - width : -1,
                        x > 0 ? c - 1 : -1}) {
      if (n >= 0 && !seen[n] && admit(n)) {
        seen[n] = true;
        stack.push_back(n);
      }
    }
  }
  return count;
}

}  // namespace swarmrl::testing
