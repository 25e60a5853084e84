# Refused: a List(Text) param.
@0xfad98538939ecd2f;

interface Bad {
  # One unsupported method.
  take @0 (names :List(Text)) -> ();
  # Takes a list of texts.
}
