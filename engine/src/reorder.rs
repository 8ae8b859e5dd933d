//! Storage in cell order: disks that are neighbours in space kept next to each other in memory.
//!
//! Every event reads the disks of nine cells. With disks stored in the order they were given, those
//! are scattered over the whole particle array once the gas has mixed, and from about 10⁴ disks on
//! (when the engine's ~300 bytes per disk outgrow the caches) nearly every neighbour is a cache
//! miss. The simulation therefore renumbers its storage in cell order from time to time (at every
//! clock rebase); the disks keep their indices at the interface (every method, outcome and
//! observer sees the index a disk was given), through a table of storage slots.

/// Reorders `data`, made of chunks of `chunk` elements, in place so that new chunk `s` is old chunk
/// `order[s]`; `order` must be a permutation. Each cycle of the permutation is walked once, with
/// one chunk of scratch, so no second copy of the data is ever held.
pub(crate) fn permute_chunks<T: Copy>(data: &mut [T], chunk: usize, order: &[u32]) {
    assert_eq!(
        data.len(),
        chunk * order.len(),
        "one chunk per entry of the order"
    );
    let mut done = vec![false; order.len()];
    let mut scratch = Vec::with_capacity(chunk);
    for start in 0..order.len() {
        if done[start] || order[start] as usize == start {
            continue;
        }
        scratch.clear();
        scratch.extend_from_slice(&data[start * chunk..(start + 1) * chunk]);
        let mut to = start;
        loop {
            done[to] = true;
            let from = order[to] as usize;
            if from == start {
                data[to * chunk..(to + 1) * chunk].copy_from_slice(&scratch);
                break;
            }
            data.copy_within(from * chunk..(from + 1) * chunk, to * chunk);
            to = from;
        }
    }
}

/// The inverse of a permutation: `inverse(order)[order[s]] = s`.
pub(crate) fn inverse(order: &[u32]) -> Vec<u32> {
    let mut inv = vec![0u32; order.len()];
    for (s, &o) in order.iter().enumerate() {
        inv[o as usize] = s as u32;
    }
    inv
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        /// In-place permutation by cycles agrees with building the permuted copy.
        #[test]
        fn permuting_in_place_equals_permuting_a_copy(
            order in (1usize..60).prop_flat_map(|n| Just((0..n as u32).collect::<Vec<_>>()).prop_shuffle()),
            chunk in 1usize..4,
        ) {
            let data: Vec<u64> = (0..order.len() * chunk).map(|x| x as u64 * 7 + 1).collect();
            let expected: Vec<u64> = order
                .iter()
                .flat_map(|&o| data[o as usize * chunk..(o as usize + 1) * chunk].to_vec())
                .collect();
            let mut permuted = data.clone();
            permute_chunks(&mut permuted, chunk, &order);
            prop_assert_eq!(permuted, expected);
            let inv = inverse(&order);
            for (s, &o) in order.iter().enumerate() {
                prop_assert_eq!(inv[o as usize] as usize, s);
            }
        }
    }
}
