//! Flat `f64` serialization helpers for the controller state.

use super::ControlError;
use crate::physics::State;

/// Appends values to a buffer.
pub(crate) struct Writer<'a>(pub(crate) &'a mut Vec<f64>);

impl Writer<'_> {
    pub(crate) fn value(&mut self, v: f64) {
        self.0.push(v);
    }

    pub(crate) fn flag(&mut self, v: bool) {
        self.0.push(if v { 1.0 } else { 0.0 });
    }

    pub(crate) fn values(&mut self, v: &[f64]) {
        self.0.extend_from_slice(v);
    }

    pub(crate) fn state(&mut self, x: &State) {
        self.0.extend(x.iter());
    }
}

/// Reads values back in the order they were written.
pub(crate) struct Reader<'a> {
    data: &'a [f64],
    position: usize,
}

impl<'a> Reader<'a> {
    pub(crate) fn new(data: &'a [f64]) -> Self {
        Self { data, position: 0 }
    }

    pub(crate) fn value(&mut self) -> Result<f64, ControlError> {
        let v = self
            .data
            .get(self.position)
            .copied()
            .ok_or(ControlError::CorruptState("too short"))?;
        self.position += 1;
        Ok(v)
    }

    pub(crate) fn flag(&mut self) -> Result<bool, ControlError> {
        match self.value()? {
            0.0 => Ok(false),
            1.0 => Ok(true),
            _ => Err(ControlError::CorruptState("flag not 0 or 1")),
        }
    }

    pub(crate) fn array<const N: usize>(&mut self) -> Result<[f64; N], ControlError> {
        let mut out = [0.0; N];
        for v in &mut out {
            *v = self.value()?;
        }
        Ok(out)
    }

    pub(crate) fn state(&mut self) -> Result<State, ControlError> {
        Ok(State::from(self.array::<8>()?))
    }

    pub(crate) fn index(&mut self) -> Result<i32, ControlError> {
        let v = self.value()?;
        if v.fract() == 0.0 && v.abs() < 1e6 {
            Ok(v as i32)
        } else {
            Err(ControlError::CorruptState("index not an integer"))
        }
    }

    pub(crate) fn remaining(&self) -> usize {
        self.data.len().saturating_sub(self.position)
    }
}
