//! Hints to the memory system: prefetching what an event will touch, and huge pages for the large
//! arrays. Neither changes what the program computes, only how long its loads wait.
//!
//! Beyond about 10⁵ disks the arrays of the engine (some 340 bytes per disk) far outgrow the reach
//! of the processor's address-translation cache (typically some 1500 entries, 6 MiB with 4 KiB
//! pages), so most loads of an event's disk, list, tree path or neighbours first walk the page
//! table; on 2 MiB pages the same entries cover 3 GiB. In its `madvise` mode (a common
//! setting of `/sys/kernel/mm/transparent_hugepage/enabled`) Linux gives huge pages to memory the
//! program asks them for before first touching it, so the large arrays are allocated here,
//! advised, and only then filled.

/// Arrays smaller than this stay on ordinary pages (a huge page is 2 MiB).
const HUGE_ARRAY_BYTES: usize = 4 << 20;

/// Asks the processor to start loading the cache line of `x` (a hint: no effect on the program's
/// meaning; nothing on other architectures).
#[inline]
pub fn prefetch<T>(x: &T) {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: a prefetch reads nothing and writes nothing; it only moves a line into the cache, and
    // the pointer comes from a reference.
    unsafe {
        use std::arch::x86_64::{_MM_HINT_T0, _mm_prefetch};
        _mm_prefetch::<_MM_HINT_T0>((x as *const T).cast());
    }
}

/// `vec![value; len]`, on huge pages if it is large and the system gives them.
pub(crate) fn filled<T: Clone>(len: usize, value: T) -> Vec<T> {
    let mut v = with_capacity(len);
    v.resize(len, value);
    v
}

/// `Vec::with_capacity(len)`, its memory advised to be backed by huge pages if it is large (to be
/// filled afterwards: pages already touched keep their size).
pub(crate) fn with_capacity<T>(len: usize) -> Vec<T> {
    let mut v = Vec::with_capacity(len);
    advise_huge_pages(&mut v);
    v
}

fn advise_huge_pages<T>(v: &mut Vec<T>) {
    let bytes = v.capacity() * std::mem::size_of::<T>();
    if bytes < HUGE_ARRAY_BYTES {
        return;
    }
    #[cfg(target_os = "linux")]
    {
        // the whole 2 MiB pages inside the allocation
        const PAGE: usize = 2 << 20;
        let start = v.as_mut_ptr() as usize;
        let (first, end) = (start.next_multiple_of(PAGE), (start + bytes) / PAGE * PAGE);
        if end > first {
            // SAFETY: MADV_HUGEPAGE changes neither the contents nor the mapping of the range, only
            // the size of the pages the kernel backs it with; the range lies inside the vector's
            // allocation, which is live. The result is ignored: a refusal leaves ordinary pages.
            unsafe {
                libc::madvise(first as *mut libc::c_void, end - first, libc::MADV_HUGEPAGE);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn filled_arrays_hold_what_vec_would_on_either_side_of_the_huge_page_threshold() {
        for len in [0, 1, 1000, HUGE_ARRAY_BYTES / 8 + 12345] {
            let v = filled(len, 7u64);
            assert_eq!(v.len(), len);
            assert!(v.iter().all(|&x| x == 7));
        }
        let mut v: Vec<[u64; 3]> = with_capacity(HUGE_ARRAY_BYTES / 16);
        assert!(v.is_empty() && v.capacity() >= HUGE_ARRAY_BYTES / 16);
        v.push([1, 2, 3]);
        assert_eq!(v, [[1, 2, 3]]);
    }
}
