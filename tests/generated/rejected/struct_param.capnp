# Refused: a struct param.
@0xf23c14eaf3d4234d;

struct Point {
  # A struct: the glue maps no structs.
  x @0 :Float64;
  # A coordinate.
}

interface Bad {
  # One unsupported method.
  take @0 (point :Point) -> ();
  # Takes a struct.
}
