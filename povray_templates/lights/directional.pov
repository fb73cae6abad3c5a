//! Light `directional` as a parallel light: {{center}} lies upstream of every finite object
//! (translator/conventions.h: parallel_light_center), {{point_at}} one unit downstream of it.
light_source {
  {{center}}
  color rgb {{color}}
  parallel
  point_at {{point_at}}{{shadowless}}
}
