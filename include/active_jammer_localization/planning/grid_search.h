// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_PLANNING_GRID_SEARCH_H
#define ACTIVE_JAMMER_LOCALIZATION_PLANNING_GRID_SEARCH_H

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "active_jammer_localization/planning/grid_graph.h"
#include "active_jammer_localization/planning/types.h"

namespace active_jammer_localization
{
namespace planning
{
/** @brief Result of one GridSearch::run(). */
struct SearchOutcome
{
  bool reached = false;         //!< a goal vertex was expanded
  bool stopped = false;         //!< the stop callback ended the search early
  int goal = -1;                //!< the goal vertex reached (F index), -1 if none
  std::size_t expansions = 0;   //!< vertices closed
};

/**
 * @brief The one A* core of the planning module (AucbStarPlanner::solve runs it).
 *
 * Best-first search with a binary heap of F indices (lazy deletion), closed-set semantics (the
 * heuristic must be consistent) and ties on f broken towards larger g. All per-vertex data lives in
 * one compact node array that is allocated once per graph and invalidated by a generation counter,
 * so run() allocates nothing after the first call on a graph.
 *
 * A Policy provides the costs:
 *   double edge(int from, int to, bool diagonal) const;  // cost of the step, > 0
 *   double heuristic(int k) const;                       // consistent lower bound of cost-to-goal
 *   double identity() const;                             // cost of the empty path, usually 0
 *   double combine(double a, double b) const;            // usually a + b
 *   bool better(double a, double b) const;               // usually a < b
 */
class GridSearch
{
public:
  GridSearch() = default;
  explicit GridSearch(GridGraphConstPtr graph) { setGraph(std::move(graph)); }

  /** @brief Use a (new) graph; reallocates the buffers only if the size changes. */
  void setGraph(GridGraphConstPtr graph)
  {
    graph_ = std::move(graph);
    const std::size_t n = graph_ ? graph_->size() : 0;
    if (nodes_.size() != n)
    {
      nodes_.assign(n, Node{});
      generation_ = 0;
    }
    expanded_.clear();
    expanded_.reserve(n);
    heap_.reserve(std::min<std::size_t>(n, 1u << 16));
  }
  const GridGraphConstPtr& graph() const { return graph_; }

  /** @brief Release the buffers (the next run() reallocates them). */
  void freeMemory()
  {
    std::vector<Node>().swap(nodes_);
    std::vector<HeapItem>().swap(heap_);
    std::vector<int>().swap(expanded_);
    generation_ = 0;
    last_start_ = -1;
  }

  /**
   * @brief Run A* from start until a vertex with is_goal(k) is expanded, the open set is empty, or stop() is true
   *        (polled every 1024 expansions).
   * @param[in] start F index of the start vertex (must be valid)
   * @param[in] connectivity 4 or 8
   */
  template <class Policy, class IsGoal, class Stop>
  SearchOutcome run(int start, int connectivity, const Policy& policy, const IsGoal& is_goal, const Stop& stop)
  {
    SearchOutcome out;
    const GridGraph& g = *graph_;
    if (nodes_.size() != g.size())
      setGraph(graph_);
    newGeneration();
    heap_.clear();
    expanded_.clear();
    last_start_ = start;

    Node& s = nodes_[start];
    s.seen = generation_;
    s.g = policy.identity();
    s.parent = -1;
    push(HeapItem{policy.combine(s.g, policy.heuristic(start)), static_cast<float>(s.g), start}, policy);

    while (!heap_.empty())
    {
      const HeapItem top = heap_.front();
      pop(policy);
      Node& nd = nodes_[top.k];
      if (nd.closed == generation_)
        continue;  // stale heap entry (lazy deletion): the vertex was already expanded with a better key
      nd.closed = generation_;
      expanded_.push_back(top.k);
      ++out.expansions;
      if (is_goal(top.k))
      {
        out.reached = true;
        out.goal = top.k;
        return out;
      }
      if ((out.expansions & 1023u) == 0 && stop())
      {
        out.stopped = true;
        return out;
      }
      const std::uint32_t orth_end = g.orthogonalEnd(top.k);
      const std::uint32_t end = g.neighbourEnd(top.k, connectivity);
      for (std::uint32_t e = g.neighbourBegin(top.k); e < end; ++e)
      {
        const int nb = g.neighbour(e);
        Node& m = nodes_[nb];
        if (m.closed == generation_)
          continue;
        const double cand = policy.combine(nd.g, policy.edge(top.k, nb, e >= orth_end));
        if (m.seen != generation_ || policy.better(cand, m.g))
        {
          m.seen = generation_;
          m.g = cand;
          m.parent = top.k;
          push(HeapItem{policy.combine(cand, policy.heuristic(nb)), static_cast<float>(cand), nb}, policy);
        }
      }
    }
    return out;
  }

  /** @brief True when k got a cost in the last run. */
  bool reached(int k) const { return nodes_[k].seen == generation_ && generation_ != 0; }
  /** @brief True when k was expanded (its cost is final) in the last run. */
  bool closed(int k) const { return nodes_[k].closed == generation_ && generation_ != 0; }
  /** @brief Cost-to-come of k in the last run (valid when reached(k)). */
  double costTo(int k) const { return nodes_[k].g; }
  /** @brief Parent of k in the last run's search tree (-1 for the start). */
  int parentOf(int k) const { return nodes_[k].parent; }
  /** @brief Vertices in expansion order of the last run. */
  const std::vector<int>& expanded() const { return expanded_; }
  int lastStart() const { return last_start_; }

  /** @brief Path start..k through the last run's tree (k must be reached). */
  IndexPath pathTo(int k) const
  {
    IndexPath p;
    for (int v = k; v >= 0; v = nodes_[v].parent)
      p.push_back(v);
    std::reverse(p.begin(), p.end());
    return p;
  }

private:
  struct Node
  {
    double g = 0.0;
    int parent = -1;
    std::uint32_t seen = 0;
    std::uint32_t closed = 0;
  };
  // 16 bytes: g is kept in single precision for tie-breaking only (exact costs live in Node::g).
  struct HeapItem
  {
    double f;
    float g;
    int k;
  };

  void newGeneration()
  {
    if (++generation_ == std::numeric_limits<std::uint32_t>::max())
    {
      std::fill(nodes_.begin(), nodes_.end(), Node{});
      generation_ = 1;
    }
  }

  // Min-heap on f; ties towards larger g (deeper vertices first) to cut expansions on plateaus.
  template <class Policy>
  static bool after(const HeapItem& a, const HeapItem& b, const Policy& p)
  {
    if (p.better(b.f, a.f))
      return true;
    if (p.better(a.f, b.f))
      return false;
    return a.g < b.g;
  }
  template <class Policy>
  void push(const HeapItem& item, const Policy& p)
  {
    heap_.push_back(item);
    std::size_t i = heap_.size() - 1;
    while (i > 0)
    {
      const std::size_t parent = (i - 1) / 2;
      if (!after(heap_[parent], item, p))
        break;
      heap_[i] = heap_[parent];
      i = parent;
    }
    heap_[i] = item;
  }
  template <class Policy>
  void pop(const Policy& p)
  {
    const HeapItem last = heap_.back();
    heap_.pop_back();
    const std::size_t n = heap_.size();
    if (n == 0)
      return;
    std::size_t i = 0;
    for (;;)
    {
      std::size_t c = 2 * i + 1;
      if (c >= n)
        break;
      if (c + 1 < n && after(heap_[c], heap_[c + 1], p))
        ++c;
      if (!after(last, heap_[c], p))
        break;
      heap_[i] = heap_[c];
      i = c;
    }
    heap_[i] = last;
  }

  GridGraphConstPtr graph_;
  std::vector<Node> nodes_;
  std::vector<HeapItem> heap_;
  std::vector<int> expanded_;
  std::uint32_t generation_ = 0;
  int last_start_ = -1;
};

}  // namespace planning
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_PLANNING_GRID_SEARCH_H
