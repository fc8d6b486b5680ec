//! The LSTM's tests: parameter count, gradients against finite differences, the batched forward
//! against the ONNX-layout stream, and training.

use rand::Rng as _;
use rand::SeedableRng as _;
use rand_chacha::ChaCha8Rng;

use super::backward::backward;
use super::cell::{self, Trace};
use super::train::masked_mse;
use super::*;

fn paper_shape() -> Shape {
    Shape {
        n_in: 10,
        hidden: 32,
        n_layers: 2,
    }
}

#[test]
fn the_papers_network_has_14146_parameters() {
    assert_eq!(Lstm::init(paper_shape(), 0).n_params(), 14_146);
    let (layers, head) = Lstm::init(paper_shape(), 0).to_onnx_layout();
    assert_eq!(
        (layers[0].w.len(), layers[0].r.len(), layers[0].bias.len()),
        (128 * 10, 128 * 32, 256)
    );
    assert_eq!(
        (layers[1].w.len(), head.weights.len(), head.bias.len()),
        (128 * 32, 64, 2)
    );
}

/// Loss of one window from a given state, and its gradient.
fn loss_and_gradient(
    model: &Lstm,
    x: &[f32],
    y: &[[f32; 2]],
    n_lanes: usize,
    state: &State,
) -> (f64, Vec<f32>) {
    let mut trace = Trace::default();
    let mut dy = Vec::new();
    cell::forward(
        &model.shape,
        &model.params,
        x,
        n_lanes,
        &mut state.clone(),
        &mut trace,
    );
    let loss = masked_mse(&trace.y, y, Some(&mut dy)).unwrap();
    let mut grads = vec![0.0; model.params.len()];
    backward(&model.shape, &model.params, x, &trace, &dy, &mut grads);
    (loss, grads)
}

#[test]
fn gradients_match_finite_differences_for_every_parameter() {
    let shape = Shape {
        n_in: 3,
        hidden: 4,
        n_layers: 2,
    };
    let (n_lanes, n_steps) = (2, 6);
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let mut model = Lstm::init(shape, 5);
    // Larger weights than the initial ones, so every gate is away from its linear regime.
    model.params.iter_mut().for_each(|p| *p *= 2.0);
    let x: Vec<f32> = (0..n_steps * n_lanes * 3)
        .map(|_| rng.random_range(-1.0..1.0))
        .collect();
    let mut y: Vec<[f32; 2]> = (0..n_steps * n_lanes)
        .map(|_| [rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0)])
        .collect();
    y[3][1] = f32::NAN;
    let mut state = State::zeros(&shape, n_lanes);
    state
        .h
        .iter_mut()
        .chain(&mut state.c)
        .for_each(|v| *v = rng.random_range(-0.5..0.5));
    let (_, grads) = loss_and_gradient(&model, &x, &y, n_lanes, &state);
    let eps = 1e-2;
    let mut worst = 0f64;
    for (idx, &analytic) in grads.iter().enumerate() {
        let at = |delta: f32| {
            let mut shifted = model.clone();
            shifted.params[idx] += delta;
            loss_and_gradient(&shifted, &x, &y, n_lanes, &state).0
        };
        let numeric = (at(eps) - at(-eps)) / (2.0 * f64::from(eps));
        let analytic = f64::from(analytic);
        let relative = (numeric - analytic).abs() / numeric.abs().max(analytic.abs()).max(1e-2);
        worst = worst.max(relative);
        assert!(
            relative < 1e-2,
            "parameter {idx}: numeric {numeric}, analytic {analytic}"
        );
    }
    println!(
        "worst relative error of {} gradients: {worst:.2e}",
        model.params.len()
    );
}

#[test]
fn batched_forward_and_onnx_stream_agree() {
    let model = Lstm::init(paper_shape(), 3);
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    let x: Vec<f32> = (0..50 * 10).map(|_| rng.random_range(-2.0..2.0)).collect();
    let batch = model.predict(&x);
    let mut stream = model.stream();
    for (frame, expected) in x.chunks_exact(10).zip(&batch) {
        let got = stream.step(frame);
        for k in 0..2 {
            assert!(
                (got[k] - expected[k]).abs() < 1e-5,
                "{got:?} vs {expected:?}"
            );
        }
    }
    stream.reset();
    assert_eq!(stream.step(&x[..10]), model.stream().step(&x[..10]));
}

#[test]
fn pytorch_layout_names_and_shapes() {
    let named = Lstm::init(paper_shape(), 0).to_pytorch_layout();
    let lengths: Vec<(&str, usize)> = named.iter().map(|(n, v)| (n.as_str(), v.len())).collect();
    assert_eq!(lengths[0], ("lstm.weight_ih_l0", 1280));
    assert_eq!(lengths[5], ("lstm.weight_hh_l1", 4096));
    assert_eq!(lengths[9], ("head.bias", 2));
    assert_eq!(lengths.iter().map(|l| l.1).sum::<usize>(), 14_146);
}

/// A sequence whose opening is a leaky integral of its input: only a stateful model can follow it.
fn integrating_sequence(seed: u64, n_frames: usize) -> Sequence {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (mut features, mut targets, mut level) = (Vec::new(), Vec::new(), 0f32);
    for _ in 0..n_frames {
        let u: f32 = rng.random_range(-1.0..1.0);
        level = 0.9 * level + 0.1 * u;
        features.push(u);
        targets.push([3.0 * level, if u > 0.0 { 1.0 } else { -1.0 }]);
    }
    Sequence::new(features, 1, targets).unwrap()
}

#[test]
fn training_lowers_the_validation_loss_and_is_deterministic() {
    let sequences: Vec<Sequence> = (0..3).map(|seed| integrating_sequence(seed, 400)).collect();
    let config = LstmConfig {
        hidden: 8,
        window: 50,
        batch_size: 6,
        max_epochs: 30,
        adam: crate::adam::AdamConfig {
            learning_rate: 1e-2,
            ..Default::default()
        },
        ..LstmConfig::default()
    };
    let (model, report) = Lstm::fit(&config, &sequences, 9).unwrap();
    assert!(
        report.best_val_loss() < 0.5 * report.val_loss[0],
        "{report:?}"
    );
    // Observed, the fit is the same, and the observer saw every epoch's losses as they came.
    let mut seen: Vec<(usize, f64, f64)> = Vec::new();
    let (again, _) = Lstm::fit_observed(&config, &sequences, 9, &mut |so_far| {
        seen.push((
            so_far.val_loss.len(),
            *so_far.train_loss.last().unwrap(),
            *so_far.val_loss.last().unwrap(),
        ));
    })
    .unwrap();
    assert_eq!(model, again);
    let expected: Vec<(usize, f64, f64)> = (0..report.val_loss.len())
        .map(|epoch| (epoch + 1, report.train_loss[epoch], report.val_loss[epoch]))
        .collect();
    assert_eq!(seen, expected);
    assert_ne!(Lstm::fit(&config, &sequences, 10).unwrap().0, model);
}
