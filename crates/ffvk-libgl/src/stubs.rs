//! Known GL 1.x–2.1 entry points ffvk does not implement. Each is exported so programs
//! link; a call records GL_INVALID_OPERATION and is reported once naming the call.
//!
//! The stubs take no parameters and return 0: under the C calling conventions of the
//! supported targets (x86-64 SysV, AArch64) arguments are passed in registers the caller
//! owns, so extra arguments are harmless and 0 is the integer/pointer result (GL_FALSE,
//! name 0, NULL) a failing call returns.

use ffvk::gl;

fn unsupported(name: &str) {
    crate::report::unsupported(name);
    crate::current::report_once(&format!("{name} is not implemented by ffvk: GL_INVALID_OPERATION recorded"));
    // Not through with_ctx: a stub is not a call that ran (the report counts it apart).
    crate::current::with_registry(|r| r.current_ctx().map(|c| c.record(gl::INVALID_OPERATION)));
}

macro_rules! stubs {
    ($($name:ident)*) => {
        $(
            #[no_mangle]
            #[doc = concat!("Unimplemented `", stringify!($name), "` (see the module docs).")]
            pub extern "C" fn $name() -> usize {
                unsupported(stringify!($name));
                0
            }
        )*
        /// The stubs by name.
        pub fn procs() -> Vec<(&'static str, usize)> {
            vec![$((stringify!($name), $name as *const () as usize)),*]
        }
    };
}

stubs! {
    glCreateShader glShaderSource
    glCompileShader glGetShaderiv glGetShaderInfoLog glDeleteShader glCreateProgram
    glAttachShader glLinkProgram glGetProgramiv glGetProgramInfoLog glUseProgram glDeleteProgram
    glGetUniformLocation glGetAttribLocation glBindAttribLocation glUniform1i glUniform1f
    glUniform2f glUniform3f glUniform4f glUniform4fv glUniformMatrix4fv glVertexAttribPointer
    glEnableVertexAttribArray glDisableVertexAttribArray glVertexAttrib4f
    glTexImage2DMultisample glGetStringi
}
