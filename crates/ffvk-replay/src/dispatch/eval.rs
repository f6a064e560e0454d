//! Evaluators: glMap1/2{f,d}, glMapGrid1/2{f,d}, glEvalCoord1/2{f,d}{,v}, glEvalPoint1/2,
//! glEvalMesh1/2 (glGetMap* are queries, accepted as harmless). The double forms of the
//! grid and coordinate calls convert to float, as GL does.

use ffvk_gl::Gl;

use super::{GlState, Outcome};
use crate::args::{Args, Result};

/// The evaluator calls.
pub fn dispatch(name: &str, a: &Args, g: &mut dyn Gl, _st: &mut GlState) -> Result<Option<Outcome>> {
    match name {
        "glMap1f" => {
            let p: Vec<f32> = a.doubles(5)?.into_iter().map(|v| v as f32).collect();
            g.map1_f(a.u(0)?, a.f(1)?, a.f(2)?, a.i(3)?, a.i(4)?, &p)
        }
        "glMap1d" => g.map1_d(a.u(0)?, a.d(1)?, a.d(2)?, a.i(3)?, a.i(4)?, &a.doubles(5)?),
        "glMap2f" => {
            let p: Vec<f32> = a.doubles(9)?.into_iter().map(|v| v as f32).collect();
            let (u1, u2, v1, v2) = (a.f(1)?, a.f(2)?, a.f(5)?, a.f(6)?);
            g.map2_f(a.u(0)?, u1, u2, a.i(3)?, a.i(4)?, v1, v2, a.i(7)?, a.i(8)?, &p)
        }
        "glMap2d" => {
            let (u1, u2, v1, v2) = (a.d(1)?, a.d(2)?, a.d(5)?, a.d(6)?);
            g.map2_d(a.u(0)?, u1, u2, a.i(3)?, a.i(4)?, v1, v2, a.i(7)?, a.i(8)?, &a.doubles(9)?)
        }
        "glMapGrid1f" | "glMapGrid1d" => g.map_grid1_f(a.i(0)?, a.f(1)?, a.f(2)?),
        "glMapGrid2f" | "glMapGrid2d" => g.map_grid2_f(a.i(0)?, a.f(1)?, a.f(2)?, a.i(3)?, a.f(4)?, a.f(5)?),
        "glEvalCoord1f" | "glEvalCoord1d" => g.eval_coord1_f(a.f(0)?),
        "glEvalCoord2f" | "glEvalCoord2d" => g.eval_coord2_f(a.f(0)?, a.f(1)?),
        "glEvalCoord1fv" | "glEvalCoord1dv" => {
            let mut u = [0.0];
            a.doubles_into(0, &mut u)?;
            g.eval_coord1_f(u[0] as f32)
        }
        "glEvalCoord2fv" | "glEvalCoord2dv" => {
            let mut uv = [0.0; 2];
            a.doubles_into(0, &mut uv)?;
            g.eval_coord2_f(uv[0] as f32, uv[1] as f32)
        }
        "glEvalPoint1" => g.eval_point1(a.i(0)?),
        "glEvalPoint2" => g.eval_point2(a.i(0)?, a.i(1)?),
        "glEvalMesh1" => g.eval_mesh1(a.u(0)?, a.i(1)?, a.i(2)?),
        "glEvalMesh2" => g.eval_mesh2(a.u(0)?, a.i(1)?, a.i(2)?, a.i(3)?, a.i(4)?),
        _ => return Ok(None),
    }
    Ok(Some(Outcome::Done))
}
