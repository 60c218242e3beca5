<?xml version="1.0"?>
<opencv_storage>
<kind>covariance</kind>
<channels>12</channels>
</opencv_storage>
