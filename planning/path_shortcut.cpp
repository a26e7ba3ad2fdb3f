#include "planning/path_shortcut.h"

namespace limbic {

std::size_t shortcutPath(const CollisionChecker& checker, Path& path, const QueryScope& scope) {
  if (path.size() < 3) return 0;
  std::size_t checks = 0;
  const auto visible = [&](std::size_t from, std::size_t to) {
    ++checks;
    return checker.segmentFree(path[from], path[to], scope);
  };

  Path result{path.front()};
  const std::size_t last = path.size() - 1;
  std::size_t anchor = 0;
  while (anchor < last) {
    // Gallop: the neighbour is reachable (the input path is valid); double the jump while the
    // segment stays free, then bisect between the last free and the first blocked jump.
    std::size_t reach = anchor + 1;
    std::size_t jump = 1;
    std::size_t blocked = last + 1;
    while (reach < last) {
      const std::size_t probe = std::min(anchor + 2 * jump, last);
      if (!visible(anchor, probe)) {
        blocked = probe;
        break;
      }
      reach = probe;
      jump *= 2;
    }
    while (blocked - reach > 1 && reach < last) {
      const std::size_t mid = reach + (blocked - reach) / 2;
      if (visible(anchor, mid))
        reach = mid;
      else
        blocked = mid;
    }
    result.push_back(path[reach]);
    anchor = reach;
  }
  path = std::move(result);
  return checks;
}

}  // namespace limbic
