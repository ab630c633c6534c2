#pragma once
// sweep-merge: the parts of a sharded sweep joined into the output the unsharded run writes, byte
// for byte (docs/sweeps.md, "Shards"). The parts must come from one sweep (the same description
// line and column header), be complete (every part 1..N once, every point of a part present) and
// disjoint; anything else is refused, naming the part.
#include <string>
#include <vector>

namespace vsa::sweep {

struct PartText {
  std::string name;  // for messages: the file it was read from
  std::string text;  // the whole part as `vsa-sim sweep --shard K/N` wrote it
};

// The merged output. Throws SpecError.
std::string merge_parts(const std::vector<PartText>& parts);

}  // namespace vsa::sweep
