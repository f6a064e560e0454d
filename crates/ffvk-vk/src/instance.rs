//! Instance creation, the validation layer (with synchronization validation) and the
//! debug messenger that records every message.
//!
//! Strategy: the messenger callback only *records* into a shared [`MessageLog`] and never
//! panics; tests assert the log is empty after device and instance destruction. The same
//! messenger create-info is chained into `vkCreateInstance` so messages of instance
//! creation and destruction are caught too. With echo on ([`set_message_echo`] or
//! `FFVK_VALIDATION_ECHO=1`) each warning and error is also written to stderr the moment
//! the layer reports it, so a process that crashes later still shows it.

use std::ffi::{c_void, CStr, CString};
use std::io::Write;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, OnceLock};

use ash::{ext, vk};

use crate::error::{check, VkError, VkResult};

/// Severity of a recorded message.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Severity {
    /// Verbose or info.
    Info,
    /// A warning: fails a test.
    Warning,
    /// An error: fails a test.
    Error,
}

/// One message from the validation layer or the loader.
#[derive(Clone, Debug)]
pub struct Message {
    /// Severity.
    pub severity: Severity,
    /// The message ID name (e.g. `VUID-...` or `SYNC-HAZARD-...`).
    pub id_name: String,
    /// The full text.
    pub text: String,
}

/// Set by [`set_message_echo`].
static ECHO: AtomicBool = AtomicBool::new(false);

/// Writes every warning and error message to stderr as the layer reports it (besides
/// recording it in the [`MessageLog`]), for every instance of the process. Also on when the
/// environment has `FFVK_VALIDATION_ECHO=1`. Stderr is unbuffered, so the line is out
/// before a later crash can lose it.
pub fn set_message_echo(on: bool) {
    ECHO.store(on, Ordering::Relaxed);
}

/// Whether messages are echoed to stderr (see [`set_message_echo`]).
pub fn message_echo() -> bool {
    static FROM_ENV: OnceLock<bool> = OnceLock::new();
    ECHO.load(Ordering::Relaxed)
        || *FROM_ENV.get_or_init(|| std::env::var("FFVK_VALIDATION_ECHO").is_ok_and(|v| v == "1"))
}

/// Thread-safe log of messages, shared between the callback and its owner.
#[derive(Clone, Default, Debug)]
pub struct MessageLog(Arc<Mutex<Vec<Message>>>);

impl MessageLog {
    /// Messages of warning or error severity recorded so far.
    pub fn problems(&self) -> Vec<Message> {
        self.lock().iter().filter(|m| m.severity >= Severity::Warning).cloned().collect()
    }
    /// Removes and returns all messages.
    pub fn take(&self) -> Vec<Message> {
        std::mem::take(&mut *self.lock())
    }
    fn push(&self, m: Message) {
        self.lock().push(m);
    }
    fn lock(&self) -> std::sync::MutexGuard<'_, Vec<Message>> {
        // A poisoned log still holds valid messages.
        self.0.lock().unwrap_or_else(|e| e.into_inner())
    }
}

/// How to create the instance.
#[derive(Clone, Debug)]
pub struct InstanceOptions {
    /// Enable VK_LAYER_KHRONOS_validation with synchronization validation.
    pub validation: bool,
    /// Extra instance extensions (e.g. for a window surface).
    pub extensions: Vec<CString>,
}

impl Default for InstanceOptions {
    fn default() -> Self {
        Self { validation: cfg!(debug_assertions), extensions: Vec::new() }
    }
}

/// The Vulkan instance plus its debug messenger. Owns both; destroys them on drop.
pub struct Instance {
    entry: ash::Entry,
    raw: ash::Instance,
    debug: Option<(ext::debug_utils::Instance, vk::DebugUtilsMessengerEXT)>,
    // Boxed so the callback's user-data pointer stays valid for the instance's lifetime.
    log: Box<MessageLog>,
    validation: bool,
}

const VALIDATION_LAYER: &CStr = c"VK_LAYER_KHRONOS_validation";

unsafe extern "system" fn messenger_callback(
    severity: vk::DebugUtilsMessageSeverityFlagsEXT,
    _types: vk::DebugUtilsMessageTypeFlagsEXT,
    data: *const vk::DebugUtilsMessengerCallbackDataEXT<'_>,
    user: *mut c_void,
) -> vk::Bool32 {
    // Never unwind across the FFI boundary, and record nothing while panicking.
    if std::thread::panicking() || data.is_null() || user.is_null() {
        return vk::FALSE;
    }
    let _ = std::panic::catch_unwind(|| {
        // SAFETY: the layer passes a valid callback-data struct for the duration of the call,
        // and `user` is the boxed MessageLog owned by the live Instance.
        let (data, log) = unsafe { (&*data, &*(user as *const MessageLog)) };
        let cstr = |p: *const std::ffi::c_char| {
            if p.is_null() {
                String::new()
            } else {
                // SAFETY: non-null strings from the layer are NUL-terminated.
                unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
            }
        };
        let severity = if severity.contains(vk::DebugUtilsMessageSeverityFlagsEXT::ERROR) {
            Severity::Error
        } else if severity.contains(vk::DebugUtilsMessageSeverityFlagsEXT::WARNING) {
            Severity::Warning
        } else {
            Severity::Info
        };
        let m = Message { severity, id_name: cstr(data.p_message_id_name), text: cstr(data.p_message) };
        if severity >= Severity::Warning {
            log::warn!("vulkan: {}", m.text);
            if message_echo() {
                // One write per message, so lines of concurrent messages do not interleave;
                // a failed write to stderr has nowhere better to go.
                let line = format!("vulkan validation {:?} {}: {}\n", m.severity, m.id_name, m.text);
                let _ = std::io::stderr().lock().write_all(line.as_bytes());
            }
        }
        log.push(m);
    });
    vk::FALSE
}

impl Instance {
    /// Loads Vulkan and creates an instance.
    pub fn new(opts: &InstanceOptions) -> VkResult<Self> {
        // SAFETY: loading the system loader library; its initialisers are trusted.
        let entry = unsafe { ash::Entry::load() }.map_err(|e| VkError::NoLoader(e.to_string()))?;
        let log = Box::new(MessageLog::default());

        let mut layers = Vec::new();
        let mut exts: Vec<*const std::ffi::c_char> = opts.extensions.iter().map(|e| e.as_ptr()).collect();
        if opts.validation {
            // SAFETY: plain query of the loader.
            let props = unsafe { entry.enumerate_instance_layer_properties() }
                .map_err(check("vkEnumerateInstanceLayerProperties"))?;
            let found = props.iter().any(|p| p.layer_name_as_c_str().ok() == Some(VALIDATION_LAYER));
            if !found {
                return Err(VkError::NoValidationLayer);
            }
            layers.push(VALIDATION_LAYER.as_ptr());
            exts.push(ext::debug_utils::NAME.as_ptr());
            exts.push(ext::validation_features::NAME.as_ptr());
        }

        let app = vk::ApplicationInfo::default()
            .application_name(c"ffvk")
            .engine_name(c"ffvk")
            .api_version(vk::API_VERSION_1_3);
        let enables = [vk::ValidationFeatureEnableEXT::SYNCHRONIZATION_VALIDATION];
        let mut features = vk::ValidationFeaturesEXT::default().enabled_validation_features(&enables);
        let mut messenger_info = messenger_create_info(&log);
        let mut info = vk::InstanceCreateInfo::default()
            .application_info(&app)
            .enabled_layer_names(&layers)
            .enabled_extension_names(&exts);
        if opts.validation {
            info = info.push_next(&mut features).push_next(&mut messenger_info);
        }
        // Held until the messenger exists (to the end of this function).
        let _lifecycle = crate::lifecycle::guard();
        // SAFETY: every pointer in `info` borrows locals that outlive the call.
        let raw = unsafe { entry.create_instance(&info, None) }.map_err(|r| match r {
            vk::Result::ERROR_INCOMPATIBLE_DRIVER => VkError::NoDevice("no Vulkan 1.3 driver".into()),
            r => check("vkCreateInstance")(r),
        })?;
        let debug = if opts.validation {
            let loader = ext::debug_utils::Instance::new(&entry, &raw);
            let info = messenger_create_info(&log);
            // SAFETY: valid instance; the log outlives the messenger (both owned by self).
            match unsafe { loader.create_debug_utils_messenger(&info, None) } {
                Ok(m) => Some((loader, m)),
                Err(r) => {
                    // SAFETY: nothing else was created from this instance yet.
                    unsafe { raw.destroy_instance(None) };
                    return Err(check("vkCreateDebugUtilsMessengerEXT")(r));
                }
            }
        } else {
            None
        };
        Ok(Self { entry, raw, debug, log, validation: opts.validation })
    }

    /// The message log shared with the messenger (clone it to inspect after drop).
    pub fn messages(&self) -> MessageLog {
        (*self.log).clone()
    }

    /// Whether the validation layer is active.
    pub fn validation(&self) -> bool {
        self.validation
    }

    pub(crate) fn raw(&self) -> &ash::Instance {
        &self.raw
    }

    pub(crate) fn entry(&self) -> &ash::Entry {
        &self.entry
    }

    /// Submits a message through the messenger, as the application (used to prove the
    /// log works without relying on a particular validation message).
    pub fn debug_message(&self, text: &str) {
        if let Some((loader, _)) = &self.debug {
            let text = CString::new(text.replace('\0', " ")).unwrap_or_default();
            let data = vk::DebugUtilsMessengerCallbackDataEXT::default().message_id_name(c"ffvk-app").message(&text);
            // SAFETY: valid instance and callback data borrowing locals.
            unsafe {
                loader.submit_debug_utils_message(
                    vk::DebugUtilsMessageSeverityFlagsEXT::WARNING,
                    vk::DebugUtilsMessageTypeFlagsEXT::GENERAL,
                    &data,
                )
            };
        }
    }
}

fn messenger_create_info(log: &MessageLog) -> vk::DebugUtilsMessengerCreateInfoEXT<'static> {
    vk::DebugUtilsMessengerCreateInfoEXT::default()
        .message_severity(vk::DebugUtilsMessageSeverityFlagsEXT::WARNING | vk::DebugUtilsMessageSeverityFlagsEXT::ERROR)
        .message_type(
            vk::DebugUtilsMessageTypeFlagsEXT::GENERAL
                | vk::DebugUtilsMessageTypeFlagsEXT::VALIDATION
                | vk::DebugUtilsMessageTypeFlagsEXT::PERFORMANCE,
        )
        .pfn_user_callback(Some(messenger_callback))
        .user_data(log as *const MessageLog as *mut c_void)
}

impl Drop for Instance {
    fn drop(&mut self) {
        let _lifecycle = crate::lifecycle::guard();
        // SAFETY: all child objects (devices) are owned by values that borrow or Arc this
        // instance and are dropped first; the messenger goes last so it sees destroy-time reports.
        unsafe {
            if let Some((loader, m)) = self.debug.take() {
                // Destroy the instance while the messenger create-info chained at creation
                // still reports; the persistent messenger must be destroyed before it.
                loader.destroy_debug_utils_messenger(m, None);
            }
            self.raw.destroy_instance(None);
        }
    }
}
