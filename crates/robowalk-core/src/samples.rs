//! The sample runner every whole-trial call shares (planar [`crate::human::batch`] and
//! 3D [`crate::tree::batch`]): one output row per sample, computed in parallel over
//! chunks of samples with one set of work buffers per chunk.
//!
//! Each sample is computed alone, in the same order of operations, whatever the chunk
//! or thread, so the results do not depend on the number of threads or on whether the
//! caller lent its buffers.

use rayon::prelude::*;

/// The output's layout: `n` rows of `width` values, split into parallel tasks of
/// `chunk` rows.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Rows {
    /// Samples (rows).
    pub n: usize,
    /// Values per row.
    pub width: usize,
    /// Rows per parallel task: below this a trial is cheaper on one thread.
    pub chunk: usize,
}

/// Runs `per_sample(data, scratch, k, row)` on every sample `k` into its row of `out`.
///
/// One set of work buffers (`new_data()`) and one `scratch()` per chunk of rows. On the
/// calling thread when rayon has one thread or the trial is one chunk (a short trial
/// then pays no hand-over to the pool, about as much as an RNEA on a loaded host), and
/// always when the caller lends its own buffers `lent` (building them costs about an
/// RNEA, so a caller of one state at a time keeps them).
pub(crate) fn for_each_sample<D, S, N, I, F>(
    lent: Option<&mut D>,
    new_data: N,
    rows: Rows,
    out: &mut [f64],
    scratch: I,
    per_sample: F,
) where
    N: Fn() -> D + Sync,
    I: Fn() -> S + Sync,
    F: Fn(&mut D, &mut S, usize, &mut [f64]) + Sync,
{
    let Rows { n, width, chunk } = rows;
    let run_chunk = |data: &mut D, index: usize, block: &mut [f64]| {
        let mut s = scratch();
        for (i, row) in block.chunks_exact_mut(width).enumerate() {
            let k = index * chunk + i;
            if k < n {
                per_sample(data, &mut s, k, row);
            }
        }
    };
    // The whole trial as chunk 0 (sample k at row k): the same per-sample results.
    match lent {
        Some(data) => run_chunk(data, 0, out),
        None if n <= chunk || rayon::current_num_threads() == 1 => run_chunk(&mut new_data(), 0, out),
        None => out
            .par_chunks_mut(width * chunk)
            .enumerate()
            .for_each(|(index, block)| run_chunk(&mut new_data(), index, block)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every row is its sample's, on the calling thread, in the pool, and in lent
    /// buffers, for trials shorter and longer than a chunk.
    #[test]
    fn every_way_of_running_fills_each_row_with_its_own_sample() {
        for n in [0, 1, 3, 4, 5, 17] {
            let rows = Rows {
                n,
                width: 2,
                chunk: 4,
            };
            let expected: Vec<f64> = (0..n).flat_map(|k| [k as f64, (k * k) as f64]).collect();
            let fill = |_: &mut (), _: &mut (), k: usize, row: &mut [f64]| {
                row.copy_from_slice(&[k as f64, (k * k) as f64])
            };
            let mut pooled = vec![f64::NAN; 2 * n];
            for_each_sample(None, || (), rows, &mut pooled, || (), fill);
            assert_eq!(pooled, expected, "n = {n}, pool");
            let mut lent = vec![f64::NAN; 2 * n];
            for_each_sample(Some(&mut ()), || (), rows, &mut lent, || (), fill);
            assert_eq!(lent, expected, "n = {n}, lent buffers");
            let one = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
            let mut single = vec![f64::NAN; 2 * n];
            one.install(|| for_each_sample(None, || (), rows, &mut single, || (), fill));
            assert_eq!(single, expected, "n = {n}, one thread");
        }
    }
}
