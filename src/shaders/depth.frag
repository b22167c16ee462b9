// Depth and stencil only (mirror marks and depth resets): no colour is written.
void main() {}
