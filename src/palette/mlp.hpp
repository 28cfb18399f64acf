// A small multilayer perceptron regressor, the stronger learner beside LASSO: one hidden tanh
// layer on standardised features, trained on squared error with L2 weight decay by Adam on
// mini-batches (Kingma & Ba 2015), the learning rate annealed to 0 along a half cosine. Several nets from different seeds are averaged by the model.
// Prediction is a fixed-size matrix-vector product with no allocation.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/rng.hpp"

namespace tessera::palette {

constexpr int kMaxHidden = 256;  // of one net, or of a merged ensemble (merge_ensemble)

struct MlpOptions {
    int hidden = 32;
    int epochs = 250;
    int batch = 32;
    double learning_rate = 3e-3;  // initial; annealed to 0
    double weight_decay = 1e-2;
};

struct Mlp {
    Eigen::MatrixXf w1;  // hidden x inputs
    Eigen::VectorXf b1;  // hidden
    Eigen::VectorXf w2;  // hidden
    float b2 = 0;

    // z: one row of standardised features (inputs long).
    double predict(const float* z) const;
};

// The mean of K nets is one net with all their hidden units, output weights divided by K:
// exact, and one matrix-vector product instead of K. All nets must have the same inputs.
Mlp merge_ensemble(const std::vector<Mlp>& nets);

// Fits y (any scale; standardised internally and mapped back) on standardised features z.
Mlp train_mlp(const Eigen::MatrixXd& z, const Eigen::VectorXd& y, const MlpOptions& opt, Rng& rng);

}  // namespace tessera::palette
