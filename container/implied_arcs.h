// The arcs of a format version 2 graph section (docs/FORMAT.md), for the
// writer (RecordedArcChoices) and the reader (DecodedArcChoices) of
// container/graph_section.cpp.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "container/entropy_coder.h"
#include "core/sketch.h"

namespace ergc::container::arc_coding {

// Version 2's implied arcs. Every boundary contour of a node lies on its
// upper side (the higher of the node's two levels, or all of them for a
// minimum) or its lower side, and starts or ends exactly one arc. So the
// arcs follow from the nodes: walking the nodes in order and each node's
// upper-side contours in order, a contour that another node has on its
// lower side is an empty arc to that node; any other one starts an arc
// through its intermediate sections up to a lower-side contour that no
// other node shares, named by its rank among the unmatched ones above,
// nearest first (the arcs of a sketch are in this order when the graph
// builder made them). The file only holds the intermediates and the ranks.

// The implied form is only used (and accepted) for at most this many arc
// ends to choose from, so that finding them stays cheap (quadratic in this).
inline constexpr std::size_t kMaxImpliedArcEnds = 1024;

//! What the implied arcs need to know of a contour: its level and the mean
//! of its grid values (integer, so that both sides rank alike).
struct ContourPlace {
  std::uint32_t level = 0;
  std::int64_t x = 0, y = 0;
};

//! The place of every contour of `s`, from its grid values `xy`.
std::vector<ContourPlace> contour_places(const Sketch& s,
                                         const std::vector<std::vector<std::int32_t>>& xy);

//! The choices the file makes for one arc of the implied form, in stream
//! order: the intermediate sections, then the rank of the upper end.
class ImpliedArcChoices {
 public:
  virtual ~ImpliedArcChoices() = default;
  virtual bool intermediates(std::size_t arc, std::vector<std::uint32_t>* contours) = 0;
  //! `candidates` are sorted nearest first; sets the chosen position.
  virtual bool rank(std::size_t arc, const std::vector<std::uint32_t>& candidates,
                    std::size_t* position) = 0;
};

//! The arcs the nodes of `s` imply with the given choices; false when the
//! nodes do not fit the scheme or a choice fails.
bool implied_arcs(const Sketch& s, const std::vector<ContourPlace>& places,
                  ImpliedArcChoices& choices, std::vector<SketchArc>* arcs);

//! The encoder's side: the choices that reproduce the sketch's own arcs,
//! recorded for the stream (an intermediate count, its contours, a rank).
class RecordedArcChoices : public ImpliedArcChoices {
 public:
  explicit RecordedArcChoices(const std::vector<SketchArc>& expected) : expected_(expected) {}
  bool intermediates(std::size_t arc, std::vector<std::uint32_t>* contours) override {
    if (arc >= expected_.size() || expected_[arc].contours.size() < 2) return false;
    const auto& all = expected_[arc].contours;
    contours->assign(all.begin() + 1, all.end() - 1);
    symbols_.push_back(contours->size());
    symbols_.insert(symbols_.end(), contours->begin(), contours->end());
    return true;
  }
  bool rank(std::size_t arc, const std::vector<std::uint32_t>& candidates,
            std::size_t* position) override {
    const auto it = std::find(candidates.begin(), candidates.end(), expected_[arc].contours.back());
    if (it == candidates.end()) return false;
    *position = static_cast<std::size_t>(it - candidates.begin());
    symbols_.push_back(*position);
    return true;
  }
  const std::vector<std::uint64_t>& symbols() const { return symbols_; }

 private:
  const std::vector<SketchArc>& expected_;
  std::vector<std::uint64_t> symbols_;
};

//! Whether two arc lists are the same, arc by arc.
bool same_arcs(const std::vector<SketchArc>& a, const std::vector<SketchArc>& b);

//! The models of the implied arcs' stream, and the one index predictor.
struct ImpliedArcModels {
  IntegerModel count, index, rank;
  std::int64_t previous_index = -1;
};

//! The reader's side: the choices as the stream holds them.
class DecodedArcChoices : public ImpliedArcChoices {
 public:
  DecodedArcChoices(RangeDecoder& rc, ImpliedArcModels& m, std::size_t contours)
      : rc_(rc), m_(m), contours_(contours) {}
  bool intermediates(std::size_t, std::vector<std::uint32_t>* out) override {
    std::uint64_t count = 0;
    if (!m_.count.decode_unsigned(rc_, &count) || count > contours_) return false;
    out->clear();
    for (std::uint64_t i = 0; i < count; ++i) {
      std::int64_t delta = 0;
      if (!m_.index.decode(rc_, &delta)) return false;
      const std::int64_t index = m_.previous_index + 1 + delta;
      if (index < 0 || static_cast<std::uint64_t>(index) >= contours_) return false;
      out->push_back(static_cast<std::uint32_t>(index));
      m_.previous_index = index;
    }
    return true;
  }
  bool rank(std::size_t, const std::vector<std::uint32_t>& candidates,
            std::size_t* position) override {
    std::uint64_t value = 0;
    if (!m_.rank.decode_unsigned(rc_, &value) || value >= candidates.size()) return false;
    *position = static_cast<std::size_t>(value);
    return true;
  }

 private:
  RangeDecoder& rc_;
  ImpliedArcModels& m_;
  std::size_t contours_;
};

}  // namespace ergc::container::arc_coding
