//! The pipelined X11 present of CPU devices (lavapipe): a thread of its own, with its own
//! XCB connection, waits for each frame's host copy (`ffvk_render::FrameCopy`) and puts it
//! on the window, while the GL thread renders the next frame.
//!
//! Where the device imports host memory (VK_EXT_external_memory_host) the ring's buffers
//! are MIT-SHM segments ([`ShmMemory`], made by [`XPresent::host_memory`]): the device
//! writes the frame upright as BGRX straight into the segment and the thread only sends
//! ShmPutImage. Otherwise the thread writes the frame upright into a segment of its own
//! (two alternate), or into XPutImage bands when the server offers no shared memory.
//!
//! glXSwapBuffers therefore returns without waiting for the device; at most
//! `ffvk_render::COPY_SLOTS` frames are in flight. glXWaitGL / glFinish / eglWaitGL wait
//! until every frame swapped so far has been processed by the X server ([`XPresent::sync`]),
//! so X rendering and XGetImage after them see the last frame, as GLX specifies.
//!
//! A separate connection (XCB is thread-safe, a program's Xlib `Display*` is not without
//! XInitThreads) sending requests for the program's window XID; two shared-memory segments
//! alternate, each reused only after a round trip has shown the server finished reading it.

use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};
use std::sync::mpsc::{self, Receiver, SyncSender};
use std::sync::{Arc, Weak};
use std::thread::JoinHandle;

use ffvk_render::FrameCopy;
use ffvk_vk::HostMemory;

#[repr(C)]
#[derive(Clone, Copy)]
struct Cookie {
    sequence: c_uint,
}

/// `xcb_get_geometry_reply_t` (xproto.h).
#[repr(C)]
struct GeometryReply {
    response_type: u8,
    depth: u8,
    sequence: u16,
    length: u32,
    root: u32,
    x: i16,
    y: i16,
    width: u16,
    height: u16,
    border_width: u16,
    pad: [u8; 2],
}

type Conn = *mut c_void;

/// The XCB (and MIT-SHM) calls the present thread makes, from the system's libxcb.
struct Xcb {
    connect: unsafe extern "C" fn(*const c_char, *mut c_int) -> Conn,
    has_error: unsafe extern "C" fn(Conn) -> c_int,
    disconnect: unsafe extern "C" fn(Conn),
    generate_id: unsafe extern "C" fn(Conn) -> u32,
    get_setup: unsafe extern "C" fn(Conn) -> *const u8,
    max_request: unsafe extern "C" fn(Conn) -> u32,
    create_gc: unsafe extern "C" fn(Conn, u32, u32, u32, *const c_void) -> Cookie,
    put_image: unsafe extern "C" fn(Conn, u8, u32, u32, u16, u16, i16, i16, u8, u8, u32, *const u8) -> Cookie,
    get_geometry: unsafe extern "C" fn(Conn, u32) -> Cookie,
    get_geometry_reply: unsafe extern "C" fn(Conn, Cookie, *mut *mut c_void) -> *mut GeometryReply,
    get_input_focus: unsafe extern "C" fn(Conn) -> Cookie,
    get_input_focus_reply: unsafe extern "C" fn(Conn, Cookie, *mut *mut c_void) -> *mut c_void,
    poll_for_queued_event: unsafe extern "C" fn(Conn) -> *mut c_void,
    request_check: unsafe extern "C" fn(Conn, Cookie) -> *mut c_void,
    flush: unsafe extern "C" fn(Conn) -> c_int,
    get_extension_data: unsafe extern "C" fn(Conn, *mut c_void) -> *const u8,
    shm: Option<Shm>,
    _libs: Vec<libloading::Library>,
}

struct Shm {
    /// `xcb_shm_id`, the extension's `xcb_extension_t`.
    id: *mut c_void,
    query_version: unsafe extern "C" fn(Conn) -> Cookie,
    query_version_reply: unsafe extern "C" fn(Conn, Cookie, *mut *mut c_void) -> *mut c_void,
    attach_checked: unsafe extern "C" fn(Conn, u32, u32, u8) -> Cookie,
    detach: unsafe extern "C" fn(Conn, u32) -> Cookie,
    #[allow(clippy::type_complexity)]
    put_image:
        unsafe extern "C" fn(Conn, u32, u32, u16, u16, u16, u16, u16, u16, i16, i16, u8, u8, u8, u32, u32) -> Cookie,
}

extern "C" {
    fn free(p: *mut c_void);
    fn shmget(key: c_int, size: usize, flags: c_int) -> c_int;
    fn shmat(id: c_int, addr: *const c_void, flags: c_int) -> *mut c_void;
    fn shmdt(addr: *const c_void) -> c_int;
    fn shmctl(id: c_int, cmd: c_int, buf: *mut c_void) -> c_int;
}

const IPC_PRIVATE: c_int = 0;
const IPC_CREAT: c_int = 0o1000;
const IPC_RMID: c_int = 0;

/// A SysV shared-memory segment mapped into this process, for the device to copy frames
/// into and the X server to read (attached to the server by the present thread).
pub struct ShmMemory {
    id: c_int,
    addr: *mut u8,
    len: usize,
}

// SAFETY: the mapping is process-wide; the pointer is only handed out through HostMemory.
unsafe impl Send for ShmMemory {}
// SAFETY: as above.
unsafe impl Sync for ShmMemory {}

impl ShmMemory {
    /// A new segment of `len` bytes (a multiple of the page size: shmat maps it page
    /// aligned). None when the system refuses.
    fn new(len: usize) -> Option<Self> {
        // SAFETY: plain SysV calls; a segment that cannot be mapped is removed at once.
        unsafe {
            let id = shmget(IPC_PRIVATE, len, IPC_CREAT | 0o600);
            if id < 0 {
                return None;
            }
            let addr = shmat(id, std::ptr::null(), 0);
            if addr as isize == -1 {
                shmctl(id, IPC_RMID, std::ptr::null_mut());
                return None;
            }
            Some(Self { id, addr: addr.cast(), len })
        }
    }
}

// SAFETY: shmat's mapping is page aligned (the allocator asks for the device's alignment,
// 4096 on lavapipe, and checks it), `len` bytes long, and unmapped only in drop.
unsafe impl HostMemory for ShmMemory {
    fn ptr(&self) -> *mut u8 {
        self.addr
    }
    fn len(&self) -> usize {
        self.len
    }
    fn as_any(&self) -> &dyn std::any::Any {
        self
    }
}

impl Drop for ShmMemory {
    fn drop(&mut self) {
        // SAFETY: our own mapping; the segment is marked for removal (again, if the
        // present thread did it when the server attached it) and goes when the server
        // detaches too.
        unsafe {
            shmctl(self.id, IPC_RMID, std::ptr::null_mut());
            shmdt(self.addr.cast());
        }
    }
}

fn load() -> Option<Xcb> {
    // SAFETY: libxcb's initialisers are safe to run; the symbols are looked up with the
    // types of xcb.h / shm.h (cookies are structs of one unsigned int, passed by value).
    unsafe {
        let lib = libloading::Library::new("libxcb.so.1").ok()?;
        let shm_lib = libloading::Library::new("libxcb-shm.so.0").ok();
        let shm = shm_lib.as_ref().and_then(|l| {
            Some(Shm {
                id: *l.get::<*mut c_void>(b"xcb_shm_id\0").ok()?,
                query_version: *l.get(b"xcb_shm_query_version\0").ok()?,
                query_version_reply: *l.get(b"xcb_shm_query_version_reply\0").ok()?,
                attach_checked: *l.get(b"xcb_shm_attach_checked\0").ok()?,
                detach: *l.get(b"xcb_shm_detach\0").ok()?,
                put_image: *l.get(b"xcb_shm_put_image\0").ok()?,
            })
        });
        let x = Xcb {
            connect: *lib.get(b"xcb_connect\0").ok()?,
            has_error: *lib.get(b"xcb_connection_has_error\0").ok()?,
            disconnect: *lib.get(b"xcb_disconnect\0").ok()?,
            generate_id: *lib.get(b"xcb_generate_id\0").ok()?,
            get_setup: *lib.get(b"xcb_get_setup\0").ok()?,
            max_request: *lib.get(b"xcb_get_maximum_request_length\0").ok()?,
            create_gc: *lib.get(b"xcb_create_gc\0").ok()?,
            put_image: *lib.get(b"xcb_put_image\0").ok()?,
            get_geometry: *lib.get(b"xcb_get_geometry\0").ok()?,
            get_geometry_reply: *lib.get(b"xcb_get_geometry_reply\0").ok()?,
            get_input_focus: *lib.get(b"xcb_get_input_focus\0").ok()?,
            get_input_focus_reply: *lib.get(b"xcb_get_input_focus_reply\0").ok()?,
            poll_for_queued_event: *lib.get(b"xcb_poll_for_queued_event\0").ok()?,
            request_check: *lib.get(b"xcb_request_check\0").ok()?,
            flush: *lib.get(b"xcb_flush\0").ok()?,
            get_extension_data: *lib.get(b"xcb_get_extension_data\0").ok()?,
            shm,
            _libs: [Some(lib), shm_lib].into_iter().flatten().collect(),
        };
        Some(x)
    }
}

/// How frames reach the server, as reported (`FFVK_GL_ERRORS=1` prints info messages).
const IN_PLACE: &str = "in place: ShmPutImage of the MIT-SHM segment the device copied into";
const BANDS_OF_HOST_MEMORY: &str = "as XPutImage bands of the host memory the device copied into";
const COPIED_SHM: &str = "copied by the present thread into its MIT-SHM segment";
const COPIED_BANDS: &str = "copied by the present thread into XPutImage bands";

/// What the GL thread sends the present thread.
enum Job {
    Frame(FrameCopy),
    /// Reply once every earlier frame has been processed by the X server.
    Sync(SyncSender<()>),
}

/// The present thread of one window.
pub struct XPresent {
    jobs: Option<SyncSender<Job>>,
    thread: Option<JoinHandle<()>>,
    /// Whether frames go through MIT-SHM (for the report of the set-up).
    pub shm: bool,
}

/// A shared-memory segment attached to the server.
struct Segment {
    id: c_int,
    seg: u32,
    addr: *mut u8,
    size: usize,
    /// A round trip sent after the segment's last put: collected before it is rewritten.
    pending: Option<Cookie>,
}

/// The present thread's side.
struct Presenter {
    x: Xcb,
    conn: Conn,
    window: u32,
    gc: u32,
    depth: u8,
    segments: Vec<Segment>,
    next: usize,
    /// Pixels of the XPutImage path (no MIT-SHM).
    plain: Vec<u8>,
    /// Requests may be this many bytes (XCB's maximum, BIG-REQUESTS included).
    max_bytes: usize,
    /// A round trip in flight after a plain put (Sync collects it).
    pending: Option<Cookie>,
    /// Ring segments ([`ShmMemory`]) attached to the server: detached once the ring
    /// dropped them.
    attached: Vec<(Weak<dyn HostMemory>, u32)>,
    /// The last frame put from its own segment, held until the server has read it.
    shown: Option<(FrameCopy, Cookie)>,
    /// The way the last frame reached the server (reported when it changes).
    path: Option<&'static str>,
}

impl XPresent {
    /// Starts the present thread for `window` of the X display named `display` (Xlib's
    /// DisplayString). None when the display cannot be reached, or the window is not a
    /// 24-bit drawable whose pixels are 32-bit little-endian words (the caller then
    /// presents through a Vulkan swapchain).
    pub fn start(display: &CStr, window: u64) -> Option<Self> {
        let name = display.to_owned();
        let (ready_tx, ready_rx) = mpsc::sync_channel::<Option<bool>>(1);
        let (tx, rx) = mpsc::sync_channel::<Job>(ffvk_render::COPY_SLOTS);
        let thread = std::thread::Builder::new()
            .name("ffvk-present".into())
            .spawn(move || match Presenter::new(&name, window as u32) {
                Some(mut p) => {
                    let _ = ready_tx.send(Some(!p.segments.is_empty() || p.x.shm.is_some()));
                    p.run(rx);
                }
                None => {
                    let _ = ready_tx.send(None);
                }
            })
            .ok()?;
        match ready_rx.recv().ok().flatten() {
            Some(shm) => Some(Self { jobs: Some(tx), thread: Some(thread), shm }),
            None => {
                let _ = thread.join();
                None
            }
        }
    }

    /// Queues a frame for the window (blocks only while the queue is full).
    pub fn frame(&mut self, copy: FrameCopy) {
        if let Some(j) = &self.jobs {
            let _ = j.send(Job::Frame(copy));
        }
    }

    /// The allocator of a frame-copy ring whose buffers are MIT-SHM segments the device
    /// writes frames into (None: the server has no MIT-SHM, or `FFVK_HOST_IMPORT=0`).
    pub fn host_memory(&self) -> Option<ffvk_render::HostAllocator> {
        if !self.shm || std::env::var("FFVK_HOST_IMPORT").is_ok_and(|v| v == "0") {
            return None;
        }
        Some(Box::new(|len, align| {
            const PAGE: u64 = 4096;
            if !PAGE.is_multiple_of(align) {
                return None;
            }
            let m = ShmMemory::new(len.checked_next_multiple_of(PAGE)? as usize)?;
            Some(Arc::new(m) as Arc<dyn HostMemory>)
        }))
    }

    /// Waits until every frame queued so far is on the window (processed by the server).
    pub fn sync(&mut self) {
        let (tx, rx) = mpsc::sync_channel(1);
        if let Some(j) = &self.jobs {
            if j.send(Job::Sync(tx)).is_ok() {
                let _ = rx.recv();
            }
        }
    }
}

impl Drop for XPresent {
    fn drop(&mut self) {
        self.jobs = None;
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

impl Presenter {
    fn new(display: &CString, window: u32) -> Option<Self> {
        let x = load()?;
        let mut screen = 0;
        // SAFETY: a NUL-terminated display name; the connection is checked and then owned
        // by this Presenter (disconnected in drop).
        let conn = unsafe { (x.connect)(display.as_ptr(), &mut screen) };
        // SAFETY: xcb_connect never returns NULL (an error connection instead).
        if conn.is_null() || unsafe { (x.has_error)(conn) } != 0 {
            if !conn.is_null() {
                // SAFETY: the error connection is still freed with xcb_disconnect.
                unsafe { (x.disconnect)(conn) };
            }
            return None;
        }
        let mut p = Self {
            x,
            conn,
            window,
            gc: 0,
            depth: 0,
            segments: Vec::new(),
            next: 0,
            plain: Vec::new(),
            max_bytes: 0,
            pending: None,
            attached: Vec::new(),
            shown: None,
            path: None,
        };
        // SAFETY: live connection; replies and errors are malloc'd by XCB and freed here.
        unsafe {
            let mut err = std::ptr::null_mut();
            let g = (p.x.get_geometry_reply)(conn, (p.x.get_geometry)(conn, window), &mut err);
            if !err.is_null() {
                free(err);
            }
            if g.is_null() {
                return None;
            }
            p.depth = (*g).depth;
            free(g.cast());
            if p.depth != 24 || !little_endian_words(p.x.get_setup, conn, p.depth) {
                return None;
            }
            p.max_bytes = (p.x.max_request)(conn) as usize * 4;
            p.gc = (p.x.generate_id)(conn);
            (p.x.create_gc)(conn, p.gc, window, 0, std::ptr::null());
            // A request of an extension the server lacks would close the connection
            // (XCB_CONN_CLOSED_EXT_NOTSUPPORTED): ask whether MIT-SHM is there first
            // (`xcb_query_extension_reply_t`: `present` at byte 8).
            if let Some(shm) = &p.x.shm {
                let ext = (p.x.get_extension_data)(conn, shm.id);
                if ext.is_null() || *ext.add(8) == 0 {
                    p.x.shm = None;
                }
            }
            if let Some(shm) = &p.x.shm {
                let mut err = std::ptr::null_mut();
                let v = (shm.query_version_reply)(conn, (shm.query_version)(conn), &mut err);
                if !err.is_null() {
                    free(err);
                }
                if v.is_null() {
                    p.x.shm = None;
                } else {
                    free(v);
                }
            }
        }
        Some(p)
    }

    fn run(&mut self, jobs: Receiver<Job>) {
        for job in jobs {
            match job {
                Job::Frame(copy) => self.show(copy),
                Job::Sync(done) => {
                    self.settle();
                    let _ = done.send(());
                }
            }
        }
    }

    /// Collects every round trip in flight: the server has processed every put.
    fn settle(&mut self) {
        if let Some((copy, c)) = self.shown.take() {
            self.round_trip_reply(c);
            drop(copy);
        }
        let pending: Vec<Cookie> =
            self.segments.iter_mut().filter_map(|s| s.pending.take()).chain(self.pending.take()).collect();
        for c in pending {
            self.round_trip_reply(c);
        }
        if self.segments.is_empty() && self.pending.is_none() && self.attached.is_empty() {
            // SAFETY: live connection.
            let c = unsafe { (self.x.get_input_focus)(self.conn) };
            self.round_trip_reply(c);
        }
    }

    fn round_trip_reply(&self, c: Cookie) {
        let mut err = std::ptr::null_mut();
        // SAFETY: the cookie came from xcb_get_input_focus on this connection, collected
        // once; reply and error are malloc'd by XCB.
        unsafe {
            let r = (self.x.get_input_focus_reply)(self.conn, c, &mut err);
            if !err.is_null() {
                free(err);
            }
            if !r.is_null() {
                free(r);
            }
        }
    }

    /// Puts one frame on the window.
    fn show(&mut self, copy: FrameCopy) {
        let (w, h) = copy.size();
        let bytes = w as usize * h as usize * 4;
        if w == 0 || h == 0 || w > u16::MAX as u32 || h > u16::MAX as u32 {
            return;
        }
        let path = match copy.in_host_memory() {
            Err(_) => return,
            Ok(Some(mem)) => {
                let mem = mem.clone();
                self.show_in_place(copy, &mem, (w, h))
            }
            Ok(None) => self.show_copied(copy, (w, h), bytes),
        };
        if self.path != Some(path) {
            self.path = Some(path);
            log::info!("window 0x{:x}: frames reach the server {path}", self.window);
        }
        // SAFETY: live connection; events (errors of a window the program destroyed) are
        // malloc'd and dropped here. Only those already read: every frame waits for a
        // round trip's reply, which reads whatever came before it, so no read per frame.
        unsafe {
            (self.x.flush)(self.conn);
            loop {
                let e = (self.x.poll_for_queued_event)(self.conn);
                if e.is_null() {
                    break;
                }
                free(e);
            }
        }
    }

    /// A frame the device wrote upright into `mem`, a ring segment: ShmPutImage from it
    /// (the copy is held until the server has read it), or XPutImage bands of it.
    /// Returns how (for the report).
    fn show_in_place(&mut self, copy: FrameCopy, mem: &Arc<dyn HostMemory>, (w, h): (u32, u32)) -> &'static str {
        match self.attached_segment(mem) {
            Some(seg) => {
                // The segment holds the frame: the device's copy completed (`in_host_memory` waited).
                let Some(c) = self.put_segment(seg, (w, h)) else { return IN_PLACE };
                if let Some((old, c)) = self.shown.replace((copy, c)) {
                    self.round_trip_reply(c);
                    drop(old);
                }
                IN_PLACE
            }
            None => {
                let bytes = w as usize * h as usize * 4;
                // SAFETY: HostMemory's contract: `len()` ≥ the frame's bytes (the ring's
                // buffer size), readable while `copy` holds the slot.
                let src = unsafe { std::slice::from_raw_parts(mem.ptr().cast_const(), bytes.min(mem.len())) };
                if let Some(c) = self.pending.take() {
                    self.round_trip_reply(c);
                }
                self.put_bands(src, (w, h));
                drop(copy);
                // SAFETY: live connection.
                self.pending = Some(unsafe { (self.x.get_input_focus)(self.conn) });
                BANDS_OF_HOST_MEMORY
            }
        }
    }

    /// ShmPutImage of a whole `w`×`h` frame from attached segment `seg` (ZPixmap, no
    /// completion event), then the request whose reply shows the server has read it.
    /// None: the server has no MIT-SHM.
    fn put_segment(&self, seg: u32, (w, h): (u32, u32)) -> Option<Cookie> {
        let put = self.x.shm.as_ref()?.put_image;
        let (w, h) = (w as u16, h as u16);
        // SAFETY: live connection, window and GC; the caller's segment is attached and
        // holds at least a `w`×`h` BGRX frame.
        Some(unsafe {
            put(self.conn, self.window, self.gc, w, h, 0, 0, w, h, 0, 0, self.depth, 2, 0, seg, 0);
            (self.x.get_input_focus)(self.conn)
        })
    }

    /// The server's id of ring segment `mem` (attached at its first frame); ring segments
    /// dropped since are detached. None: not a segment, or the server refused it.
    fn attached_segment(&mut self, mem: &Arc<dyn HostMemory>) -> Option<u32> {
        let shm = self.x.shm.as_ref()?;
        let (detach, attach_checked) = (shm.detach, shm.attach_checked);
        let conn = self.conn;
        self.attached.retain(|(m, seg)| {
            let alive = m.strong_count() > 0;
            if !alive {
                // SAFETY: live connection; the ring dropped the segment, so no frame in
                // flight uses it (`shown` holds its frame's copy).
                unsafe { detach(conn, *seg) };
            }
            alive
        });
        if let Some((_, seg)) = self.attached.iter().find(|(m, _)| std::ptr::addr_eq(m.as_ptr(), Arc::as_ptr(mem))) {
            return Some(*seg);
        }
        let id = mem.as_any().downcast_ref::<ShmMemory>()?.id;
        // SAFETY: live connection; the segment exists (`mem` maps it). Once the server has
        // attached it, it is marked for removal so it goes with both sides' detach.
        unsafe {
            let seg = (self.x.generate_id)(conn);
            let err = (self.x.request_check)(conn, attach_checked(conn, seg, id as u32, 1));
            if !err.is_null() {
                // Refused (e.g. a server on another host): MIT-SHM is not tried again.
                free(err);
                self.x.shm = None;
                return None;
            }
            shmctl(id, IPC_RMID, std::ptr::null_mut());
            self.attached.push((Arc::downgrade(mem), seg));
            Some(seg)
        }
    }

    /// A frame the thread writes out itself: into a segment of its own, or bands. Returns
    /// how (for the report).
    fn show_copied(&mut self, copy: FrameCopy, (w, h): (u32, u32), bytes: usize) -> &'static str {
        if let Some(i) = self.segment(bytes) {
            let seg = &mut self.segments[i];
            // SAFETY: the segment maps `size` ≥ `bytes` bytes, and the server finished
            // reading it (its round trip was collected in `segment`).
            let dst = unsafe { std::slice::from_raw_parts_mut(seg.addr, bytes) };
            if copy.write_bgra(dst, (w, h)).is_err() {
                return COPIED_SHM;
            }
            drop(copy);
            let seg_id = seg.seg;
            let Some(c) = self.put_segment(seg_id, (w, h)) else { return COPIED_SHM };
            self.segments[i].pending = Some(c);
            COPIED_SHM
        } else {
            let mut plain = std::mem::take(&mut self.plain);
            plain.resize(bytes, 0);
            if copy.write_bgra(&mut plain, (w, h)).is_err() {
                self.plain = plain;
                return COPIED_BANDS;
            }
            drop(copy);
            if let Some(c) = self.pending.take() {
                self.round_trip_reply(c);
            }
            self.put_bands(&plain, (w, h));
            self.plain = plain;
            // SAFETY: live connection.
            self.pending = Some(unsafe { (self.x.get_input_focus)(self.conn) });
            COPIED_BANDS
        }
    }

    /// XPutImage of `src` (upright BGRX rows of `w`×`h`) in bands that fit a request.
    fn put_bands(&self, src: &[u8], (w, h): (u32, u32)) {
        // Bands that fit a request (its header is 24 bytes).
        let row = w as usize * 4;
        let rows = ((self.max_bytes.saturating_sub(64)) / row).clamp(1, h as usize);
        for y0 in (0..h as usize).step_by(rows) {
            let n = rows.min(h as usize - y0);
            let Some(band) = src.get(y0 * row..(y0 + n) * row) else { return };
            // SAFETY: live connection, window and GC; XCB has sent or copied `band`
            // when the call returns.
            unsafe {
                (self.x.put_image)(
                    self.conn,
                    2,
                    self.window,
                    self.gc,
                    w as u16,
                    n as u16,
                    0,
                    y0 as i16,
                    0,
                    self.depth,
                    band.len() as u32,
                    band.as_ptr(),
                )
            };
        }
    }

    /// The shared-memory segment to write the next frame of `bytes` into, idle (None:
    /// no MIT-SHM, or it failed).
    fn segment(&mut self, bytes: usize) -> Option<usize> {
        let detach = self.x.shm.as_ref()?.detach;
        if self.segments.len() < 2 {
            let s = self.attach(bytes)?;
            self.segments.push(s);
            self.next = self.segments.len() - 1;
        }
        let i = self.next;
        self.next = (self.next + 1) % self.segments.len();
        if let Some(c) = self.segments[i].pending.take() {
            self.round_trip_reply(c);
        }
        if self.segments[i].size < bytes {
            let fresh = self.attach(bytes)?;
            let old = std::mem::replace(&mut self.segments[i], fresh);
            // SAFETY: the server is done with the old segment (round trip above).
            unsafe {
                detach(self.conn, old.seg);
                shmdt(old.addr.cast());
            }
        }
        Some(i)
    }

    /// A new segment of `bytes`, attached (None: the server refused it, then MIT-SHM is
    /// not used again).
    fn attach(&mut self, bytes: usize) -> Option<Segment> {
        let attach_checked = self.x.shm.as_ref()?.attach_checked;
        // SAFETY: plain SysV calls; the id is marked for removal once both sides attached,
        // so the segment goes away with the process even if it dies.
        unsafe {
            let id = shmget(IPC_PRIVATE, bytes, IPC_CREAT | 0o600);
            if id < 0 {
                self.x.shm = None;
                return None;
            }
            let addr = shmat(id, std::ptr::null(), 0);
            if addr as isize == -1 {
                shmctl(id, IPC_RMID, std::ptr::null_mut());
                self.x.shm = None;
                return None;
            }
            let seg = (self.x.generate_id)(self.conn);
            let err = (self.x.request_check)(self.conn, attach_checked(self.conn, seg, id as u32, 1));
            shmctl(id, IPC_RMID, std::ptr::null_mut());
            if !err.is_null() {
                free(err);
                shmdt(addr);
                self.x.shm = None;
                return None;
            }
            Some(Segment { id, seg, addr: addr.cast(), size: bytes, pending: None })
        }
    }
}

impl Drop for Presenter {
    fn drop(&mut self) {
        self.settle();
        // SAFETY: the server has processed every put (settle); segments are detached on
        // both sides, then the connection is closed.
        unsafe {
            for (_, seg) in self.attached.drain(..) {
                if let Some(shm) = &self.x.shm {
                    (shm.detach)(self.conn, seg);
                }
            }
            for s in self.segments.drain(..) {
                if let Some(shm) = &self.x.shm {
                    (shm.detach)(self.conn, s.seg);
                }
                let _ = s.id;
                shmdt(s.addr.cast());
            }
            (self.x.flush)(self.conn);
            (self.x.disconnect)(self.conn);
        }
    }
}

/// Whether the server takes ZPixmap images of `depth` as 32-bit little-endian words
/// (the setup's image byte order and the depth's pixmap format).
///
/// # Safety
/// `conn` is a live connection.
unsafe fn little_endian_words(get_setup: unsafe extern "C" fn(Conn) -> *const u8, conn: Conn, depth: u8) -> bool {
    // SAFETY: xcb_setup_t (xproto.h): the fixed 40-byte part, the vendor string padded to
    // 4 bytes, then `pixmap_formats_len` 8-byte xcb_format_t; the setup outlives `conn`.
    unsafe {
        let s = get_setup(conn);
        if s.is_null() {
            return false;
        }
        let vendor_len = u16::from_ne_bytes([*s.add(24), *s.add(25)]) as usize;
        let formats = *s.add(29) as usize;
        let lsb_first = *s.add(30) == 0;
        let base = s.add(40 + vendor_len.div_ceil(4) * 4);
        lsb_first && (0..formats).any(|i| *base.add(i * 8) == depth && *base.add(i * 8 + 1) == 32)
    }
}
