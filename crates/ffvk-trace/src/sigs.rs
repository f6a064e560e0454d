//! Signatures: a signature is spelled out in full on its first use and
//! referred to by id afterwards.

use std::sync::Arc;

use crate::parser::{capped_capacity, Parser};
use crate::value::{BitmaskSig, EnumSig, FunctionSig, StackFrame, StructSig};
use crate::Result;

impl Parser {
    /// `call_sig = id (function_name count arg_name*)?` once the caller has read the id:
    /// the known signature, or the definition that follows the id on its first use.
    pub(crate) fn function_sig_of(&mut self, id: u64) -> Result<Arc<FunctionSig>> {
        if let Some(sig) = self.functions.get(&id) {
            return Ok(sig.clone());
        }
        self.charge_sig(crate::parser::ENTRY_COST)?;
        let name = self.name("function name")?;
        let count = self.stream.uint("argument count")?;
        let max = u64::from(self.limits.max_args);
        if count > max {
            return Err(self.stream.too_large("argument count", count, max));
        }
        let mut arg_names = Vec::with_capacity(capped_capacity(count));
        for _ in 0..count {
            arg_names.push(self.name("argument name")?);
        }
        let sig = Arc::new(FunctionSig { id, name, arg_names });
        self.functions.insert(id, sig.clone());
        Ok(sig)
    }

    /// `enum_sig = id (count (name value)+)?` (version >= 3).
    pub(crate) fn enum_sig(&mut self) -> Result<Arc<EnumSig>> {
        let id = self.stream.uint("enum signature id")?;
        if let Some(sig) = self.enums.get(&id) {
            return Ok(sig.clone());
        }
        self.charge_sig(crate::parser::ENTRY_COST)?;
        let count = self.stream.uint("enum value count")?;
        let mut values = Vec::with_capacity(capped_capacity(count));
        for _ in 0..count {
            let name = self.name("enum name")?;
            let value = self.typed_sint("enum signature value")?;
            values.push((name, value));
        }
        let sig = Arc::new(EnumSig { id, values });
        self.enums.insert(id, sig.clone());
        Ok(sig)
    }

    /// `enum_sig = id (name value)?` (version < 3): one name/value pair per
    /// signature, and the value of the enum is the signature's.
    pub(crate) fn old_enum_sig(&mut self) -> Result<Arc<EnumSig>> {
        let id = self.stream.uint("enum signature id")?;
        if let Some(sig) = self.enums.get(&id) {
            return Ok(sig.clone());
        }
        self.charge_sig(crate::parser::ENTRY_COST)?;
        let name = self.name("enum name")?;
        let value = self.typed_sint("enum signature value")?;
        let sig = Arc::new(EnumSig { id, values: vec![(name, value)] });
        self.enums.insert(id, sig.clone());
        Ok(sig)
    }

    /// `bitmask_sig = id (count (name uint)+)?`
    pub(crate) fn bitmask_sig(&mut self) -> Result<Arc<BitmaskSig>> {
        let id = self.stream.uint("bitmask signature id")?;
        if let Some(sig) = self.bitmasks.get(&id) {
            return Ok(sig.clone());
        }
        self.charge_sig(crate::parser::ENTRY_COST)?;
        let count = self.stream.uint("bitmask flag count")?;
        let mut flags = Vec::with_capacity(capped_capacity(count));
        for _ in 0..count {
            let name = self.name("bitmask flag name")?;
            let bits = self.stream.uint("bitmask flag value")?;
            flags.push((name, bits));
        }
        let sig = Arc::new(BitmaskSig { id, flags });
        self.bitmasks.insert(id, sig.clone());
        Ok(sig)
    }

    /// `struct_sig = id (struct_name count member_name*)?`
    pub(crate) fn struct_sig(&mut self) -> Result<Arc<StructSig>> {
        let id = self.stream.uint("struct signature id")?;
        if let Some(sig) = self.structs.get(&id) {
            return Ok(sig.clone());
        }
        self.charge_sig(crate::parser::ENTRY_COST)?;
        let name = self.name("struct name")?;
        let count = self.stream.uint("struct member count")?;
        let max = u64::from(self.limits.max_args);
        if count > max {
            return Err(self.stream.too_large("struct member count", count, max));
        }
        let mut member_names = Vec::with_capacity(capped_capacity(count));
        for _ in 0..count {
            member_names.push(self.name("struct member name")?);
        }
        let sig = Arc::new(StructSig { id, name, member_names });
        self.structs.insert(id, sig.clone());
        Ok(sig)
    }

    /// `count frame*`; a frame's details appear only on its id's first
    /// occurrence.
    pub(crate) fn backtrace(&mut self) -> Result<Vec<Arc<StackFrame>>> {
        let count = self.stream.uint("backtrace frame count")?;
        let mut frames = Vec::with_capacity(capped_capacity(count));
        for _ in 0..count {
            let id = self.stream.uint("backtrace frame id")?;
            // The call holds one pointer per frame; new frames are interned.
            self.charge_call(std::mem::size_of::<Arc<StackFrame>>() as u64)?;
            if let Some(frame) = self.frames.get(&id) {
                frames.push(frame.clone());
                continue;
            }
            self.charge_sig(crate::parser::ENTRY_COST)?;
            let mut frame = StackFrame::default();
            loop {
                match self.stream.byte("backtrace frame detail")? {
                    0x00 => break,
                    0x01 => frame.module = Some(self.name("backtrace module")?),
                    0x02 => frame.function = Some(self.name("backtrace function")?),
                    0x03 => frame.filename = Some(self.name("backtrace file name")?),
                    0x04 => frame.line = Some(self.stream.uint("backtrace line number")?),
                    0x05 => frame.offset = Some(self.stream.uint("backtrace offset")?),
                    other => return Err(self.stream.corrupt(format!("unknown backtrace frame detail 0x{other:02x}"))),
                }
            }
            let frame = Arc::new(frame);
            self.frames.insert(id, frame.clone());
            frames.push(frame);
        }
        Ok(frames)
    }
}
