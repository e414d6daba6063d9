//! A small allocator for the text and exercise modules: blocks of power-of-two sizes, each
//! size with its own free list, carved from the top of wasm memory as it grows. It has no
//! coalescing and no headers, so it is ~0.5 KB of code against dlmalloc's ~3 KB gzipped
//! (issue 22: each .wasm ≤ 40 KB gzipped). Those modules allocate little and briefly (a
//! parse, a trace, an exercise and its verdicts, freed when the call returns), so the blocks
//! freed by one call serve the next, and memory stays near twice the largest call's peak.
//! The core keeps dlmalloc: its bulk buffers are large, long-lived and of any size.
//!
//! A block of size 2ᵏ is aligned to 2ᵏ (to 64 KiB at most), so a block freed by one layout
//! serves any other layout of its size class.

/// The smallest block: room for the free list's link, and the alignment of an f64.
const MIN_BLOCK: usize = 8;
/// The largest alignment a block gets: a wasm page.
const PAGE: usize = 65536;

/// The allocator's state: the free lists (head addresses, 0 for none) and the unused memory.
pub struct SizeClasses {
    free: [usize; usize::BITS as usize],
    /// The first unused byte, and the end of the memory this has (0, 0 before it has any).
    next: usize,
    end: usize,
}

impl SizeClasses {
    /// No memory yet (const, for a static).
    #[must_use]
    pub const fn new() -> Self {
        SizeClasses { free: [0; usize::BITS as usize], next: 0, end: 0 }
    }

    /// The size class of a layout: the exponent of its block size. None if it has none.
    fn class(size: usize, align: usize) -> Option<u32> {
        let block = size.max(align).max(MIN_BLOCK).checked_next_power_of_two()?;
        (align <= PAGE).then_some(block.trailing_zeros())
    }

    /// A block for `size` bytes aligned to `align` (a power of two), or 0 if memory cannot
    /// be had. `grow(bytes)` asks for at least that much more memory and says where it starts
    /// and how long it is (None: there is none); memory that does not start where this one
    /// ends (something else grew it meanwhile) starts a new stretch.
    ///
    /// # Safety
    /// Every address this has given and not taken back, and every address `grow` gives, must
    /// be memory this may write (a free block holds the link to the next).
    #[inline(never)] // one copy, not one in every allocation LTO can see
    pub unsafe fn alloc(&mut self, size: usize, align: usize, grow: impl FnOnce(usize) -> Option<(usize, usize)>) -> usize {
        let Some(class) = Self::class(size, align) else { return 0 };
        let head = self.free[class as usize];
        if head != 0 {
            // SAFETY: a free block is this allocator's memory; its first word is the link.
            self.free[class as usize] = unsafe { *(head as *const usize) };
            return head;
        }
        let block = 1usize << class;
        let place = |next: usize| next.checked_next_multiple_of(block.min(PAGE)).and_then(|start| Some((start, start.checked_add(block)?)));
        let Some((mut start, mut stop)) = place(self.next) else { return 0 };
        if stop > self.end {
            // Enough for the block even if the new memory is not next to this.
            let Some((at, len)) = grow(block + (block.min(PAGE) - 1)) else { return 0 };
            // Checked: at 4 GiB the end of wasm memory is one past usize::MAX.
            let Some(end) = at.checked_add(len) else { return 0 };
            if at != self.end {
                self.next = at;
            }
            self.end = end;
            let Some(placed) = place(self.next) else { return 0 };
            (start, stop) = placed;
            if stop > self.end {
                return 0;
            }
        }
        self.next = stop;
        start
    }

    /// Takes back a block from [`Self::alloc`] with the same size and alignment.
    ///
    /// # Safety
    /// `addr` came from `alloc(size, align, …)` and is not used after this.
    #[inline(never)]
    pub unsafe fn dealloc(&mut self, addr: usize, size: usize, align: usize) {
        let Some(class) = Self::class(size, align) else { return };
        // SAFETY: the block is ours again and at least a word long and aligned.
        unsafe { *(addr as *mut usize) = self.free[class as usize] };
        self.free[class as usize] = addr;
    }

    /// Whether a block for (`size`, `align`) can hold `new_size` bytes as it is.
    #[must_use]
    pub fn fits(size: usize, align: usize, new_size: usize) -> bool {
        Self::class(size, align).is_some() && Self::class(size, align) == Self::class(new_size, align)
    }

    /// Starts at `base`, the end of memory that is there already (nothing below it is used).
    pub fn start_at(&mut self, base: usize) {
        if self.end == 0 {
            self.next = base;
            self.end = base;
        }
    }
}

impl Default for SizeClasses {
    fn default() -> Self {
        Self::new()
    }
}

/// The global allocator of the text and exercise modules, over wasm memory.
#[cfg(all(target_arch = "wasm32", not(feature = "core-exports"), any(feature = "text-exports", feature = "exercise-exports")))]
mod wasm {
    use super::{SizeClasses, PAGE};
    use core::arch::wasm32::{memory_grow, memory_size};
    use std::alloc::{GlobalAlloc, Layout};
    use std::cell::UnsafeCell;

    struct Global(UnsafeCell<SizeClasses>);

    // SAFETY: these modules are single-threaded wasm (no atomics, no threads).
    unsafe impl Sync for Global {}

    #[global_allocator]
    static GLOBAL: Global = Global(UnsafeCell::new(SizeClasses::new()));

    /// Grows wasm memory by at least `bytes`: where the new memory starts and its length
    /// (None: it could not).
    fn grow(bytes: usize) -> Option<(usize, usize)> {
        let pages = bytes.div_ceil(PAGE);
        let before = memory_grow(0, pages);
        // No overflow: memory that grew is at most 4 GiB, so before + pages ≤ 65536 pages,
        // and each product below is less than 4 GiB (their sum may be 4 GiB: alloc checks it).
        (before != usize::MAX).then_some((before * PAGE, pages * PAGE))
    }

    unsafe impl GlobalAlloc for Global {
        unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
            // SAFETY: single-threaded, and no call into the allocator re-enters it.
            let heap = unsafe { &mut *self.0.get() };
            // The memory there at start-up holds the stack and statics: take only what grows.
            // (At the first allocation memory is its initial size, far below 4 GiB: no overflow.)
            heap.start_at(memory_size(0) * PAGE);
            // SAFETY: what it gives is memory grown for it, or blocks freed back to it.
            unsafe { heap.alloc(layout.size(), layout.align(), grow) as *mut u8 }
        }

        unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
            // SAFETY: as in alloc; ptr came from alloc with this layout (GlobalAlloc's contract).
            unsafe { (*self.0.get()).dealloc(ptr as usize, layout.size(), layout.align()) }
        }

        #[inline(never)]
        unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
            if SizeClasses::fits(layout.size(), layout.align(), new_size) {
                return ptr;
            }
            // SAFETY: GlobalAlloc's contract: the new layout is valid, ptr is live.
            unsafe {
                let new_layout = Layout::from_size_align_unchecked(new_size, layout.align());
                let new = self.alloc(new_layout);
                if !new.is_null() {
                    std::ptr::copy_nonoverlapping(ptr, new, layout.size().min(new_size));
                    self.dealloc(ptr, layout);
                }
                new
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::alloc::{alloc_zeroed, dealloc, Layout};

    /// An arena of `pages` wasm pages, aligned as wasm memory is, that `grow` hands out.
    struct Arena {
        base: usize,
        layout: Layout,
        given: usize,
    }

    impl Arena {
        fn new(pages: usize) -> Arena {
            let layout = Layout::from_size_align(pages * PAGE, PAGE).unwrap();
            // SAFETY: the layout is not empty.
            let base = unsafe { alloc_zeroed(layout) } as usize;
            assert_ne!(base, 0);
            Arena { base, layout, given: 0 }
        }

        fn grow(&mut self, bytes: usize) -> Option<(usize, usize)> {
            let got = bytes.div_ceil(PAGE) * PAGE;
            (self.given + got <= self.layout.size()).then(|| {
                self.given += got;
                (self.base + self.given - got, got)
            })
        }
    }

    impl Drop for Arena {
        fn drop(&mut self) {
            // SAFETY: allocated in new with this layout.
            unsafe { dealloc(self.base as *mut u8, self.layout) };
        }
    }

    fn heap(arena: &Arena) -> SizeClasses {
        let mut h = SizeClasses::new();
        h.start_at(arena.base);
        h
    }

    #[test]
    fn blocks_are_aligned_to_their_size_do_not_overlap_and_are_reused_by_size_class() {
        let mut arena = Arena::new(8);
        let mut h = heap(&arena);
        let mut take = |h: &mut SizeClasses, size, align| unsafe { h.alloc(size, align, |b| arena.grow(b)) };
        let a = take(&mut h, 3, 1);
        let b = take(&mut h, 24, 8);
        let c = take(&mut h, 100, 4);
        assert_eq!((a % 8, b % 32, c % 128), (0, 0, 0));
        assert!(a + 8 <= b && b + 32 <= c, "{a:#x} {b:#x} {c:#x}");
        unsafe { h.dealloc(b, 24, 8) };
        // Another layout of the same class (17–32 bytes) gets the freed block; another class does not.
        assert_eq!(take(&mut h, 32, 16), b);
        let d = take(&mut h, 20, 4);
        assert_ne!(d, b);
        assert!(d >= c + 128);
    }

    #[test]
    fn a_freed_block_is_written_only_with_its_link_and_a_list_is_last_in_first_out() {
        let mut arena = Arena::new(8);
        let mut h = heap(&arena);
        let blocks: Vec<usize> = (0..3).map(|_| unsafe { h.alloc(64, 8, |b| arena.grow(b)) }).collect();
        for &p in &blocks {
            unsafe { h.dealloc(p, 64, 8) };
        }
        let again: Vec<usize> = (0..3).map(|_| unsafe { h.alloc(64, 8, |_| None) }).collect();
        assert_eq!(again, blocks.iter().rev().copied().collect::<Vec<_>>());
        // The lists are empty again: the next block is new memory.
        assert!(unsafe { h.alloc(64, 8, |b| arena.grow(b)) } > blocks[2]);
    }

    #[test]
    fn memory_that_cannot_grow_and_impossible_layouts_give_no_block() {
        let mut arena = Arena::new(2);
        let mut h = heap(&arena);
        let big = unsafe { h.alloc(PAGE, 8, |b| arena.grow(b)) };
        assert_eq!(big, arena.base);
        assert_eq!(unsafe { h.alloc(2 * PAGE, 8, |b| arena.grow(b)) }, 0, "only one page is left");
        assert_eq!(unsafe { h.alloc(usize::MAX / 2 + 2, 1, |b| arena.grow(b)) }, 0);
        assert_eq!(unsafe { h.alloc(8, 2 * PAGE, |b| arena.grow(b)) }, 0);
        // A failed request leaves what there is usable.
        assert_eq!(unsafe { h.alloc(PAGE, 8, |b| arena.grow(b)) }, arena.base + PAGE);
    }

    #[test]
    fn memory_grown_elsewhere_in_between_is_not_handed_out() {
        let mut arena = Arena::new(4);
        let mut h = heap(&arena);
        let first = unsafe { h.alloc(8, 8, |b| arena.grow(b)) };
        assert_eq!(first, arena.base);
        // Something else takes the next page; the allocator's next memory starts after it.
        arena.grow(1);
        let big = unsafe { h.alloc(PAGE, 8, |b| arena.grow(b)) };
        assert_eq!(big, arena.base + 2 * PAGE);
    }

    #[test]
    fn memory_whose_end_is_past_the_last_address_gives_no_block() {
        let mut h = SizeClasses::new();
        h.start_at(usize::MAX - PAGE + 1);
        // What grow gives would end one past usize::MAX (wasm32 memory at 4 GiB): refused, not wrapped.
        assert_eq!(unsafe { h.alloc(8, 8, |_| Some((usize::MAX - PAGE + 1, PAGE))) }, 0);
    }

    #[test]
    fn a_block_grows_in_place_within_its_size_class_only() {
        assert!(SizeClasses::fits(20, 8, 32));
        assert!(SizeClasses::fits(1, 1, 8));
        assert!(!SizeClasses::fits(20, 8, 33));
        assert!(!SizeClasses::fits(64, 8, 16), "shrinking to another class moves it, so that the block goes back to its own list");
    }
}
