// Line 2 below has an undeclared identifier on purpose (shader compiler error test).
vec4 broken() { return vec4(undeclared_value); }
