use handscope_model_runtime::{HandStateModel, State};

/// `frames` (rows of the model's width) streamed one at a time from `state`: the estimates, one
/// pair per frame, flattened.
pub fn streamed(model: &HandStateModel, state: State, frames: &[f32]) -> Vec<f32> {
    let mut streamer = model.streamer_from(state).unwrap();
    let estimates: Vec<[f32; 2]> = frames
        .chunks(model.width())
        .map(|frame| streamer.step(frame).unwrap())
        .collect();
    estimates.as_flattened().to_vec()
}
