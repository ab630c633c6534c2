#include "vsa/core/sweep_merge.hpp"

#include <charconv>
#include <nlohmann/json.hpp>
#include <string_view>

#include "vsa/core/sweep.hpp"

namespace vsa::sweep {

namespace {

constexpr std::string_view kSweepTag = "# vsa-sim sweep ";
constexpr std::string_view kShardTag = "# shard ";

struct ParsedPart {
  std::string_view description;  // the first line, with its line break
  std::string_view header;       // the column header, with its line break
  Shard shard;
  std::size_t points = 0;
  std::vector<std::string_view> rows;  // with their line breaks, in the part's order
};

[[noreturn]] void refuse(const PartText& p, const std::string& why) {
  throw SpecError("sweep-merge: " + p.name + ": " + why);
}

// The next line of `text` from `pos`, its '\n' included; a missing final line break is refused.
std::string_view next_line(const PartText& p, std::string_view text, std::size_t& pos) {
  const std::size_t end = text.find('\n', pos);
  if (end == std::string_view::npos) refuse(p, "truncated (the last line has no line break)");
  const std::string_view line = text.substr(pos, end + 1 - pos);
  pos = end + 1;
  return line;
}

std::size_t row_point(const PartText& p, std::string_view row) {
  std::size_t i = 0;
  const auto [end, ec] = std::from_chars(row.data(), row.data() + row.size(), i);
  if (ec != std::errc{} || end == row.data() || *end != ',') {
    refuse(p, "a row does not start with its point index: " + std::string(row.substr(0, 40)));
  }
  return i;
}

ParsedPart parse_part(const PartText& p) {
  ParsedPart part;
  const std::string_view text = p.text;
  std::size_t pos = 0;
  if (!text.starts_with(kSweepTag)) refuse(p, "not the output of vsa-sim sweep");
  part.description = next_line(p, text, pos);
  const std::string_view json =
      part.description.substr(kSweepTag.size(), part.description.size() - kSweepTag.size() - 1);
  const nlohmann::json d = nlohmann::json::parse(json, nullptr, false);
  if (d.is_discarded() || !d.is_object() || !d.contains("points") ||
      !d["points"].is_number_unsigned()) {
    refuse(p, "the sweep's description line is damaged");
  }
  part.points = d["points"].get<std::size_t>();
  const std::string_view shard_line = next_line(p, text, pos);
  if (!shard_line.starts_with(kShardTag)) {
    refuse(p, "not a part of a sharded sweep (no '# shard K/N' line)");
  }
  part.shard =
      parse_shard(shard_line.substr(kShardTag.size(), shard_line.size() - kShardTag.size() - 1));
  if (pos == text.size()) refuse(p, "no column header");
  part.header = next_line(p, text, pos);
  while (pos < text.size()) part.rows.push_back(next_line(p, text, pos));
  // Exactly the part's points, in order: each is in the part, after the previous, and there are
  // as many as the part has.
  std::size_t previous = 0;
  for (std::size_t r = 0; r < part.rows.size(); ++r) {
    const std::size_t i = row_point(p, part.rows[r]);
    if (i >= part.points || !part.shard.has(i) || (r > 0 && i <= previous)) {
      refuse(p, "point " + std::to_string(i) + " does not belong in shard " +
                    std::to_string(part.shard.k) + "/" + std::to_string(part.shard.n) +
                    " at this place");
    }
    previous = i;
  }
  const std::size_t expected = part.shard.count(part.points);
  if (part.rows.size() != expected) {
    refuse(p, "incomplete: " + std::to_string(part.rows.size()) + " of its " +
                  std::to_string(expected) + " points");
  }
  return part;
}

}  // namespace

std::string merge_parts(const std::vector<PartText>& texts) {
  if (texts.empty()) throw SpecError("sweep-merge: no parts given");
  std::vector<ParsedPart> parts;
  for (const PartText& t : texts) parts.push_back(parse_part(t));
  const ParsedPart& first = parts.front();
  const std::size_t n = first.shard.n;
  std::vector<const ParsedPart*> by_k(n, nullptr);
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const ParsedPart& part = parts[p];
    if (part.description != first.description || part.header != first.header) {
      refuse(texts[p], "from another sweep than " + texts.front().name);
    }
    if (part.shard.n != n) {
      refuse(texts[p], "shard of " + std::to_string(part.shard.n) + " parts, " +
                           texts.front().name + " of " + std::to_string(n));
    }
    if (by_k[part.shard.k - 1] != nullptr) {
      refuse(texts[p],
             "shard " + std::to_string(part.shard.k) + "/" + std::to_string(n) + " given twice");
    }
    by_k[part.shard.k - 1] = &part;
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (by_k[k] == nullptr) {
      throw SpecError("sweep-merge: shard " + std::to_string(k + 1) + "/" + std::to_string(n) +
                      " is missing");
    }
  }
  std::string out(first.description);
  out += first.header;
  // Point i is row i / n of part i % n + 1 (each part holds exactly its points, in order).
  for (std::size_t i = 0; i < first.points; ++i) out += by_k[i % n]->rows[i / n];
  return out;
}

}  // namespace vsa::sweep
