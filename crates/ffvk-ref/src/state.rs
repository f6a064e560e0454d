//! State queries: glGetIntegerv/glGetFloatv with the right number of values.

use crate::queries::{list_length_pname, value_count, QUERY_BUFFER_LEN};
use crate::RefGl;

impl RefGl {
    /// How many values `pname` returns, and a buffer size large enough for GL's write.
    fn query_shape(&self, pname: u32) -> (usize, usize) {
        match list_length_pname(pname) {
            Some(len_pname) => {
                let n = usize::try_from(self.get_int(len_pname)).unwrap_or(0);
                (n, n.max(QUERY_BUFFER_LEN))
            }
            None => (value_count(pname), QUERY_BUFFER_LEN),
        }
    }

    pub(crate) fn get_integer_v_impl(&mut self, pname: u32) -> Vec<i32> {
        let (n, cap) = self.query_shape(pname);
        let mut buf = vec![0i32; cap];
        let g = self.current();
        // SAFETY: context current; `buf` is larger than what GL writes for `pname`.
        unsafe { g.GetIntegerv(pname, buf.as_mut_ptr()) };
        buf.truncate(n);
        buf
    }

    pub(crate) fn get_float_v_impl(&mut self, pname: u32) -> Vec<f32> {
        let (n, cap) = self.query_shape(pname);
        let mut buf = vec![0f32; cap];
        let g = self.current();
        // SAFETY: context current; `buf` is larger than what GL writes for `pname`.
        unsafe { g.GetFloatv(pname, buf.as_mut_ptr()) };
        buf.truncate(n);
        buf
    }
}
