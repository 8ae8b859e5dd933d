//! The clock rate this core gives one thread, from a chain of dependent integer additions (one per
//! cycle on every x86-64 core), for turning collisions per second into instructions per cycle on
//! virtual machines that offer no cycle counter (the book's speed chapter, "Against the targets").
//!
//! `cargo run --release -p engine --example clock` prints five measurements of 4·10⁹ additions each;
//! pin it to a core with `taskset -c 1` as the speed runs are. Time the host takes from this
//! virtual machine counts against the rate, as it does against the engine's.

#[cfg(target_arch = "x86_64")]
fn main() {
    const ROUNDS: u64 = 500_000_000;
    for _ in 0..5 {
        let start = std::time::Instant::now();
        // SAFETY: the block only adds to a scratch register and counts another down; it touches
        // no memory and declares both registers, and the flags, as clobbered.
        unsafe {
            std::arch::asm!(
                "2:",
                "add {x}, 1", "add {x}, 1", "add {x}, 1", "add {x}, 1",
                "add {x}, 1", "add {x}, 1", "add {x}, 1", "add {x}, 1",
                "dec {n}",
                "jnz 2b",
                x = inout(reg) 0u64 => _,
                n = inout(reg) ROUNDS => _,
                options(nomem, nostack),
            );
        }
        let seconds = start.elapsed().as_secs_f64();
        println!("{:.3} GHz", 8.0 * ROUNDS as f64 / seconds / 1e9);
    }
}

#[cfg(not(target_arch = "x86_64"))]
fn main() {
    eprintln!("error: the clock example counts x86-64 additions; this is another architecture");
    std::process::exit(2);
}
