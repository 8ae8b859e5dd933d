//! The per-disk event lists L_i, in one flat array of fixed-size blocks.
use super::{CODE_BASE, Event, Target};
use serde::{Deserialize, Serialize};

/// Largest disk index the packed events can name.
pub const MAX_DISKS: usize = CODE_BASE as usize;

/// The lists L_i of all disks in one flat array, each list unsorted with its earliest entry tracked.
///
/// Disk i owns a block of `capacity + 1` consecutive 16-byte slots: the first is the list's header
/// (its length, the position of its earliest event, and its horizon, see below), the others hold the
/// events. Everything an operation on L_i reads is then in the first one or two cache lines of the
/// block, as lists are short; a header kept in separate arrays cost a cache miss of its own.
///
/// A list that is full drops its latest event (the new one or a stored one) and remembers the time of
/// the earliest event dropped so far, its *horizon*. When the horizon becomes the disk's next event,
/// a [`Target::Repredict`] event clears the list and predicts everything again from the present state.
/// Nothing is lost: every dropped event lies at or after the horizon, and the fresh prediction at the
/// horizon finds whichever of them are still valid. With the default capacity overflow is rare
/// (counted in the simulation's counters).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct EventLists {
    capacity: usize,
    slots: Vec<Event>,
}

/// The header of a list, stored in the first slot of its block: the horizon in the time field, the
/// length in the code and the position of the earliest event in the counter.
impl Event {
    const fn header(horizon: f64, len: u32, best: u32) -> Event {
        Event {
            time: horizon,
            code: len,
            counter: best,
        }
    }
}

impl EventLists {
    /// Default number of slots per disk.
    pub const DEFAULT_CAPACITY: usize = 12;

    /// Empty lists for `n` disks with `capacity` (1 … 255) slots each.
    pub fn new(n: usize, capacity: usize) -> Self {
        assert!(
            (1..=255).contains(&capacity),
            "list capacity must be 1 … 255"
        );
        let mut slots = crate::memory::filled(
            n * (capacity + 1),
            Event::new(f64::INFINITY, Target::Repredict),
        );
        for i in 0..n {
            slots[i * (capacity + 1)] = Event::header(f64::INFINITY, 0, 0);
        }
        EventLists { capacity, slots }
    }

    /// Slots per disk.
    pub fn capacity(&self) -> usize {
        self.capacity
    }

    /// Position of the header of disk `i`'s block; its events follow it.
    #[inline]
    fn base(&self, i: usize) -> usize {
        i * (self.capacity + 1)
    }

    #[inline]
    fn list(&self, i: usize) -> &[Event] {
        let b = self.base(i);
        &self.slots[b + 1..b + 1 + self.slots[b].code as usize]
    }

    /// Time of the earliest event of disk `i` (its horizon included), +∞ if none.
    #[inline]
    pub fn min_time(&self, i: usize) -> f64 {
        let h = self.slots[self.base(i)];
        let listed = if h.code == 0 {
            f64::INFINITY
        } else {
            self.slots[self.base(i) + 1 + h.counter as usize].time
        };
        listed.min(h.time)
    }

    /// The earliest listed event of disk `i` (its horizon left out; an empty list gives whatever
    /// its first slot holds): a hint of what the disk's next event will touch, not the event itself.
    #[inline]
    pub fn earliest_hint(&self, i: usize) -> Event {
        let b = self.base(i);
        self.slots[b + 1 + self.slots[b].counter as usize]
    }

    /// Adds an event for disk `i`; returns `false` if the list was full and an event was dropped.
    #[inline]
    pub fn push(&mut self, i: usize, e: Event) -> bool {
        self.list_mut(i).push_if(e, true)
    }

    /// The list of disk `i`, for a run of pushes: the block's place is found once, not at each
    /// push (the compiler cannot keep it in registers across the writes to the slots, which for
    /// all it knows could change the lists' capacity).
    #[inline]
    pub fn list_mut(&mut self, i: usize) -> List<'_> {
        let b = self.base(i);
        List {
            block: &mut self.slots[b..b + 1 + self.capacity],
        }
    }

    /// Finds the earliest listed event of disk `i` again (out of line: inlined into the event
    /// loop's removals, it cost 28 instructions per collision more than the call at ρ_A = 0.3).
    #[inline(never)]
    fn rescan(&mut self, i: usize) {
        self.list_mut(i).rescan();
    }

    /// The earliest event of disk `i`, left where it is (a [`Target::Repredict`] at the horizon if
    /// that comes first); `None` if the list is empty and has no horizon. The event loop reads it
    /// first and removes it with [`remove_earliest`](Self::remove_earliest) only where the list
    /// lives on: after a collision or a wall the list is cleared, and the removal would be wasted.
    #[inline]
    pub fn earliest(&self, i: usize) -> Option<Event> {
        let b = self.base(i);
        let h = self.slots[b];
        let first = self.slots[b + 1 + h.counter as usize];
        if h.time < f64::INFINITY && (h.code == 0 || h.time <= first.time) {
            return Some(Event::new(h.time, Target::Repredict));
        }
        (h.code > 0).then_some(first)
    }

    /// Removes the earliest listed event of disk `i` (the one [`earliest`](Self::earliest) returns
    /// when that is not the horizon, which stays); the last event takes its place.
    #[inline]
    pub fn remove_earliest(&mut self, i: usize) {
        let b = self.base(i);
        let h = self.slots[b];
        if h.code > 0 {
            self.slots[b + 1 + h.counter as usize] = self.slots[b + h.code as usize];
            self.slots[b].code -= 1;
            self.rescan(i);
        }
    }

    /// Empties the list of disk `i` (and forgets its horizon).
    #[inline]
    pub fn clear(&mut self, i: usize) {
        let b = self.base(i);
        self.slots[b] = Event::header(f64::INFINITY, 0, 0);
    }

    /// Starts loading the first two cache lines of disk `i`'s block: the header and the first events.
    #[inline]
    pub fn prefetch(&self, i: usize) {
        let b = self.base(i);
        crate::memory::prefetch(&self.slots[b]);
        if let Some(e) = self.slots.get(b + 4) {
            crate::memory::prefetch(e);
        }
    }

    /// Number of events listed for disk `i`.
    pub fn len(&self, i: usize) -> usize {
        self.slots[self.base(i)].code as usize
    }

    /// The events of disk `i`, in no order (the horizon is not among them).
    pub fn events(&self, i: usize) -> &[Event] {
        self.list(i)
    }

    /// Renumbers the disks: the list of new disk s is the list of old disk `order[s]`, and every
    /// partner named in an event is renamed by `renamed` (old index → new).
    pub fn renumber(&mut self, order: &[u32], renamed: &[u32]) {
        crate::reorder::permute_chunks(&mut self.slots, self.capacity + 1, order);
        for block in self.slots.chunks_exact_mut(self.capacity + 1) {
            let len = block[0].code as usize;
            for e in &mut block[1..1 + len] {
                if e.code < CODE_BASE {
                    e.code = renamed[e.code as usize];
                }
            }
        }
    }

    /// Shifts every time by −`dt` (clock rebasing).
    pub fn shift(&mut self, dt: f64) {
        for block in self.slots.chunks_exact_mut(self.capacity + 1) {
            let len = block[0].code as usize;
            block[0].time -= dt;
            for e in &mut block[1..1 + len] {
                e.time -= dt;
            }
        }
    }

    /// Bytes of heap memory held.
    pub fn heap_bytes(&self) -> usize {
        self.slots.capacity() * std::mem::size_of::<Event>()
    }
}

/// One disk's block of [`EventLists`]: its header, then its slots.
#[derive(Debug)]
pub struct List<'a> {
    block: &'a mut [Event],
}

impl List<'_> {
    /// Adds an event if `keep`, without a branch on `keep` while the list has room (the event is
    /// written to the first free slot either way, and counted only if kept). Returns `false` if the
    /// list was full and an event was dropped.
    #[inline]
    pub fn push_if(&mut self, e: Event, keep: bool) -> bool {
        let h = self.block[0];
        let len = h.code as usize;
        if len + 1 < self.block.len() {
            let earlier = (len == 0) | (e.time < self.block[1 + h.counter as usize].time);
            // field by field: copying `e` whole would reload it from where it was just built,
            // as one 16-byte load of three smaller stores, which the store buffer cannot forward
            let slot = &mut self.block[1 + len];
            (slot.time, slot.code, slot.counter) = (e.time, e.code, e.counter);
            let best = std::hint::select_unpredictable(keep & earlier, len as u32, h.counter);
            self.block[0] = Event::header(h.time, h.code + keep as u32, best);
            return true;
        }
        !keep || self.push_full(e)
    }

    /// A push into a full list: the latest event goes, and the horizon remembers it.
    #[cold]
    fn push_full(&mut self, e: Event) -> bool {
        let (header, list) = self
            .block
            .split_first_mut()
            .expect("a block has its header");
        let latest = (0..list.len())
            .max_by(|&a, &b| list[a].time.total_cmp(&list[b].time))
            .unwrap_or(0);
        if e.time >= list[latest].time {
            header.time = header.time.min(e.time);
        } else {
            let dropped = std::mem::replace(&mut list[latest], e).time;
            header.time = header.time.min(dropped);
            self.rescan();
        }
        false
    }

    /// Finds the earliest listed event again.
    fn rescan(&mut self) {
        let list = &self.block[1..1 + self.block[0].code as usize];
        let mut best = 0;
        for (k, x) in list.iter().enumerate().skip(1) {
            if x.time < list[best].time {
                best = k;
            }
        }
        self.block[0].counter = best as u32;
    }
}
