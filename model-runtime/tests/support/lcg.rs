use handscope_model_runtime::{Dense, LstmLayer};

/// A seeded LCG (Knuth's MMIX constants): reproducible weights and frames with no new dependency.
pub struct Lcg(pub u64);

impl Lcg {
    /// Uniform in [-1, 1).
    pub fn next(&mut self) -> f32 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 40) as f32 / (1u64 << 23) as f32 - 1.0
    }

    pub fn vec(&mut self, n: usize, scale: f32) -> Vec<f32> {
        (0..n).map(|_| self.next() * scale).collect()
    }
}

/// A dense layer of seeded weights, scaled by 1/√n_in.
pub fn dense(rng: &mut Lcg, n_in: usize, n_out: usize) -> Dense {
    let scale = 1.0 / (n_in as f32).sqrt();
    Dense {
        n_in,
        n_out,
        weights: rng.vec(n_out * n_in, scale),
        bias: rng.vec(n_out, 0.5),
    }
}

/// An LSTM layer of seeded weights, scaled by 1/√hidden.
pub fn lstm_layer(rng: &mut Lcg, n_in: usize, hidden: usize) -> LstmLayer {
    let scale = 1.0 / (hidden as f32).sqrt();
    LstmLayer {
        n_in,
        hidden,
        w: rng.vec(4 * hidden * n_in, scale),
        r: rng.vec(4 * hidden * hidden, scale),
        bias: rng.vec(8 * hidden, scale),
    }
}
