#include "amosclimb/control/neural_net.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace amosclimb {
namespace {

TEST(Transfer, EachFunctionOfThePaper) {
  EXPECT_DOUBLE_EQ(transfer(Transfer::kTanh, 0.7), std::tanh(0.7));
  EXPECT_DOUBLE_EQ(transfer(Transfer::kTanh, -3.0), -std::tanh(3.0));
  EXPECT_DOUBLE_EQ(transfer(Transfer::kSigmoid, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(transfer(Transfer::kSigmoid, 2.0), 1.0 / (1.0 + std::exp(-2.0)));
  EXPECT_DOUBLE_EQ(transfer(Transfer::kLinear, -1.25), -1.25);
  EXPECT_DOUBLE_EQ(transfer(Transfer::kLinearThreshold, -0.3), 0.0);
  EXPECT_DOUBLE_EQ(transfer(Transfer::kLinearThreshold, 0.3), 0.3);
}

TEST(NeuralNet, StartsAtZeroActivityWithItsTransfersOutput) {
  NeuralNet tanh_net(3);
  NeuralNet sigmoid_net(2, Transfer::kSigmoid);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(tanh_net.activity(i), 0.0);
    EXPECT_EQ(tanh_net.output(i), 0.0);
  }
  EXPECT_EQ(sigmoid_net.output(1), 0.5);
}

TEST(NeuralNet, SetActivityAppliesTheNeuronsOwnTransfer) {
  NeuralNet net(2);
  net.set_transfer(1, Transfer::kLinear);
  net.set_activity(0, 2.0);
  net.set_activity(1, 2.0);
  EXPECT_DOUBLE_EQ(net.output(0), std::tanh(2.0));
  EXPECT_DOUBLE_EQ(net.output(1), 2.0);
}

// a_i(t+1) = sum_j w_ij o_j(t) + theta_i + input_i(t), o_i = tanh(a_i)
TEST(NeuralNet, UpdateIsTheAdditiveNeuronOfThePaper) {
  NeuralNet net(3);
  net.set_activity(0, 0.4);
  net.set_activity(1, -0.9);
  net.set_weight(2, 0, 1.5);
  net.set_weight(2, 1, -0.5);
  net.set_weight(2, 2, 0.25);
  net.set_bias(2, 0.1);
  Eigen::VectorXd input = Eigen::VectorXd::Zero(3);
  input(2) = 0.05;
  const double o0 = std::tanh(0.4), o1 = std::tanh(-0.9), o2 = 0.0;
  net.step(input);
  const double a2 = 1.5 * o0 - 0.5 * o1 + 0.25 * o2 + 0.1 + 0.05;
  EXPECT_DOUBLE_EQ(net.activity(2), a2);
  EXPECT_DOUBLE_EQ(net.output(2), std::tanh(a2));
  // unconnected neurons decay to their bias at once: activity is not carried over
  EXPECT_EQ(net.activity(0), 0.0);
  EXPECT_EQ(net.output(1), 0.0);
  // the input counts for one step only
  net.step();
  EXPECT_DOUBLE_EQ(net.activity(2), 0.25 * std::tanh(a2) + 0.1);
}

// every neuron reads the outputs of the previous step, so a chain adds a step per layer
TEST(NeuralNet, UpdateIsSynchronousOneStepPerLayer) {
  NeuralNet net(3, Transfer::kLinear);
  net.set_weight(1, 0, 1.0);
  net.set_weight(2, 1, 1.0);
  Eigen::VectorXd pulse = Eigen::VectorXd::Zero(3);
  pulse(0) = 1.0;
  net.step(pulse);
  EXPECT_EQ(net.output(0), 1.0);
  EXPECT_EQ(net.output(1), 0.0);
  EXPECT_EQ(net.output(2), 0.0);
  net.step();
  EXPECT_EQ(net.output(0), 0.0);
  EXPECT_EQ(net.output(1), 1.0);
  EXPECT_EQ(net.output(2), 0.0);
  net.step();
  EXPECT_EQ(net.output(1), 0.0);
  EXPECT_EQ(net.output(2), 1.0);
}

// the paper's so(2) weights (w00 = w11 = 1.4, w01 = -w10 = 0.18 + mi) oscillate from a kick
TEST(NeuralNet, So2WeightsOfThePaperOscillate) {
  const double mi = 0.03;
  NeuralNet net(2);
  net.set_weight(0, 0, 1.4);
  net.set_weight(1, 1, 1.4);
  net.set_weight(0, 1, 0.18 + mi);
  net.set_weight(1, 0, -(0.18 + mi));
  net.set_activity(0, 0.1);
  int sign_changes = 0;
  double prev = net.output(0), peak = 0.0;
  for (int t = 0; t < 1000; ++t) {
    net.step();
    if ((net.output(0) < 0) != (prev < 0)) ++sign_changes;
    prev = net.output(0);
    if (t > 500) peak = std::max(peak, std::abs(net.output(0)));
  }
  EXPECT_GE(sign_changes, 20);  // period about 87.5 steps: about 23 half periods in 1000
  EXPECT_LE(sign_changes, 25);
  EXPECT_GT(peak, 0.8);  // a sustained oscillation, not a decay
  EXPECT_LT(peak, 1.0);
}

}  // namespace
}  // namespace amosclimb
