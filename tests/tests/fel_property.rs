//! Invalidation and ordering: the CBTs (arity two and four), the lazy heap and the calendar queue always name the same next
//! event as a full linear scan.

use engine::fel::{Event, EventLists, Target};
use engine::{Calendar, Cbt, Cbt4, EventQueue, LazyHeap, LinearScan, Side};
use proptest::prelude::*;

proptest! {
    #[test]
    fn every_queue_names_the_linear_scans_next_event_after_any_updates(
        leaves in 1usize..70,
        updates in prop::collection::vec((0usize..70, prop_oneof![Just(f64::INFINITY), Just(1.0), 0.0f64..100.0]), 1..300),
    ) {
        let mut cbt = Cbt::with_leaves(leaves);
        let mut cbt4 = Cbt4::with_leaves(leaves);
        let mut heap = LazyHeap::with_leaves(leaves);
        let mut calendar = Calendar::with_leaves(leaves);
        let mut scan = LinearScan::with_leaves(leaves);
        for (leaf, t) in updates {
            let leaf = leaf % leaves;
            cbt.set(leaf, t);
            cbt4.set(leaf, t);
            heap.set(leaf, t);
            calendar.set(leaf, t);
            scan.set(leaf, t);
            let expected = scan.peek();
            prop_assert_eq!(cbt.peek(), expected);
            prop_assert_eq!(cbt4.peek(), expected);
            // an empty heap names leaf 0 at +∞, as the others do when every leaf is at +∞
            prop_assert_eq!(heap.peek(), expected);
            prop_assert_eq!(calendar.peek(), expected);
        }
    }

    #[test]
    fn taking_the_root_out_first_names_the_runner_up_and_changes_nothing_else(
        leaves in 1usize..70,
        times in prop::collection::vec(prop_oneof![Just(f64::INFINITY), Just(1.0), 0.0f64..100.0], 70),
        events in prop::collection::vec((0usize..70, prop_oneof![Just(f64::INFINITY), Just(1.0), 0.0f64..100.0]), 1..200),
    ) {
        // the event loop's pattern: take the root out, set other leaves, set the root's new time
        let mut cbt = Cbt::with_leaves(leaves);
        let mut cbt4 = Cbt4::with_leaves(leaves);
        let mut heap = LazyHeap::with_leaves(leaves);
        let mut calendar = Calendar::with_leaves(leaves);
        let mut scan = LinearScan::with_leaves(leaves);
        for (leaf, &t) in times.iter().take(leaves).enumerate() {
            cbt.set(leaf, t);
            cbt4.set(leaf, t);
            heap.set(leaf, t);
            calendar.set(leaf, t);
            scan.set(leaf, t);
        }
        for (other, t) in events {
            let (root, _) = scan.peek();
            scan.set(root, f64::INFINITY);
            let runner_up = scan.peek().0;
            prop_assert_eq!(cbt.take_root(), Some(runner_up));
            prop_assert_eq!(cbt.peek(), scan.peek());
            prop_assert_eq!(cbt4.take_root(), Some(runner_up));
            prop_assert_eq!(cbt4.peek(), scan.peek());
            prop_assert_eq!(heap.take_root(), Some(runner_up));
            prop_assert_eq!(calendar.take_root(), None);
            let other = other % leaves;
            if other != root {
                cbt.set(other, t);
                cbt4.set(other, t);
                heap.set(other, t);
                calendar.set(other, t);
                scan.set(other, t);
            }
            cbt.set(root, t + 0.5);
            cbt4.set(root, t + 0.5);
            heap.set(root, t + 0.5);
            calendar.set(root, t + 0.5);
            scan.set(root, t + 0.5);
            prop_assert_eq!(cbt.peek(), scan.peek());
            prop_assert_eq!(cbt4.peek(), scan.peek());
            prop_assert_eq!(heap.peek(), scan.peek());
            prop_assert_eq!(calendar.peek(), scan.peek());
        }
    }

    #[test]
    fn event_lists_pop_in_time_order_as_hinted_and_recover_dropped_events_at_the_horizon(
        times in prop::collection::vec(0.0f64..100.0, 1..40),
        capacity in 1usize..8,
    ) {
        let mut lists = EventLists::new(1, capacity);
        for (k, &t) in times.iter().enumerate() {
            lists.push(0, Event::new(t, Target::Disk { partner: k as u32, counter: 0 }));
        }
        // popped in order; once the horizon comes up, everything later is dropped, to be re-predicted
        let mut sorted = times.clone();
        sorted.sort_by(f64::total_cmp);
        let mut last = f64::NEG_INFINITY;
        let mut popped = 0;
        loop {
            // the hint the lookahead reads names the event that comes out next (but the horizon)
            let hint = lists.earliest_hint(0);
            let Some(e) = lists.earliest(0) else { break };
            lists.remove_earliest(0);
            if e.target() != Target::Repredict {
                prop_assert_eq!((hint.time, hint.target()), (e.time, e.target()));
            }
            prop_assert!(e.time >= last);
            last = e.time;
            if e.target() == Target::Repredict {
                prop_assert!(times.len() > capacity);
                prop_assert_eq!(e.time, sorted[popped]);
                break;
            }
            prop_assert_eq!(e.time, sorted[popped]);
            popped += 1;
        }
        prop_assert!(popped >= capacity.min(times.len()));
    }
}

#[test]
fn packed_events_keep_their_targets() {
    for target in [
        Target::Disk {
            partner: 12345,
            counter: 7,
        },
        Target::Wall(Side::Top),
        Target::Cross(Side::Left),
        Target::Repredict,
    ] {
        assert_eq!(Event::new(1.5, target).target(), target);
    }
}
