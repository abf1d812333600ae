// The Morse relation and the cycle count, on hand-made graphs.
#include "erg/invariants.h"

#include <gtest/gtest.h>

namespace ergc::erg {
namespace {

Node node_of_degree(std::size_t degree, std::uint32_t component = 0) {
  Node node;
  node.contours.assign(degree, 0);
  node.component = component;
  return node;
}

Arc arc(std::uint32_t lower, std::uint32_t upper) {
  Arc a;
  a.lower_node = lower;
  a.upper_node = upper;
  return a;
}

ComponentTopology component(long euler, long genus) {
  ComponentTopology c;
  c.euler = euler;
  c.genus = genus;
  return c;
}

// An upright torus: minimum, split, merge, maximum.
const std::vector<Node> kTorusNodes = {node_of_degree(1), node_of_degree(3), node_of_degree(3),
                                       node_of_degree(1)};

TEST(Invariants, UprightTorusGraphSatisfiesTheMorseRelation) {
  const auto graph = measure_invariants(kTorusNodes, {arc(0, 1), arc(1, 2), arc(1, 2), arc(2, 3)},
                                        {component(0, 1)});
  ASSERT_EQ(graph.size(), 1u);
  EXPECT_EQ(graph[0].nodes, 4u);
  EXPECT_EQ(graph[0].arcs, 4u);
  EXPECT_EQ(graph[0].node_sum, 0);  // 1 - 1 - 1 + 1
  EXPECT_EQ(graph[0].graph_components, 1u);
  EXPECT_EQ(graph[0].loops, 1);
  EXPECT_EQ(graph[0].euler, 0);
  EXPECT_EQ(graph[0].genus, 1);
  EXPECT_TRUE(graph[0].morse_ok());
}

TEST(Invariants, MissingArcBreaksTheCycleCount) {
  const auto graph =
      measure_invariants(kTorusNodes, {arc(0, 1), arc(1, 2), arc(2, 3)}, {component(0, 1)});
  EXPECT_EQ(graph[0].loops, 0);
  EXPECT_FALSE(graph[0].morse_ok());
}

TEST(Invariants, DisconnectedGraphOfOneComponentIsRefused) {
  // Two spheres' worth of nodes claimed by one sphere: sum 4 != 2, two pieces.
  const std::vector<Node> nodes = {node_of_degree(1), node_of_degree(1), node_of_degree(1),
                                   node_of_degree(1)};
  const auto graph = measure_invariants(nodes, {arc(0, 1), arc(2, 3)}, {component(2, 0)});
  EXPECT_EQ(graph[0].graph_components, 2u);
  EXPECT_EQ(graph[0].node_sum, 4);
  EXPECT_EQ(graph[0].loops, 0);
  EXPECT_FALSE(graph[0].morse_ok());
}

TEST(Invariants, EachMeshComponentIsMeasuredOnItsOwn) {
  // Component 0 a torus cut through its hole (two handle-like nodes, two
  // empty arcs), component 1 a sphere; nodes interleaved.
  const std::vector<Node> nodes = {node_of_degree(2, 0), node_of_degree(1, 1), node_of_degree(2, 0),
                                   node_of_degree(1, 1)};
  const auto graph = measure_invariants(nodes, {arc(0, 2), arc(0, 2), arc(1, 3)},
                                        {component(0, 1), component(2, 0)});
  ASSERT_EQ(graph.size(), 2u);
  EXPECT_EQ(graph[0].nodes, 2u);
  EXPECT_EQ(graph[0].arcs, 2u);
  EXPECT_EQ(graph[0].loops, 1);
  EXPECT_EQ(graph[0].node_sum, 0);
  EXPECT_TRUE(graph[0].morse_ok());
  EXPECT_EQ(graph[1].nodes, 2u);
  EXPECT_EQ(graph[1].arcs, 1u);
  EXPECT_EQ(graph[1].loops, 0);
  EXPECT_EQ(graph[1].node_sum, 2);
  EXPECT_TRUE(graph[1].morse_ok());
}

}  // namespace
}  // namespace ergc::erg
